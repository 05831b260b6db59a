<routes>
  <route id="0" town="Town06">
    <waypoint x="30.814" y="5.038" z="0.0" pitch="0.0" roll="0.0" yaw="-4.511" />
    <waypoint x="128.350" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="128.350" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="221.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="261.650" y="165.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="245.079" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="64.812" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="128.350" y="180.859" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="159.533" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="261.650" y="184.791" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="1" town="Town06">
    <waypoint x="443.143" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="391.650" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="498.664" y="7.491" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="514.360" y="193.173" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="425.659" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="505.841" y="12.222" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="2" town="Town06">
    <waypoint x="490.222" y="1.818" z="0.0" pitch="0.0" roll="0.0" yaw="6.127" />
    <waypoint x="501.097" y="215.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="317.045" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="506.643" y="8.569" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="518.350" y="139.988" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="515.695" y="199.621" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="3" town="Town06">
    <waypoint x="128.350" y="137.698" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="195.000" y="221.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="311.799" y="221.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="128.350" y="180.698" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="154.374" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="4" town="Town06">
    <waypoint x="205.771" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="261.650" y="55.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-1.650" y="57.473" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="261.650" y="39.553" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="199.879" y="-1.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="89.879" y="-1.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="23.021" y="-0.181" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="5" town="Town06">
    <waypoint x="128.350" y="168.225" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="21.336" y="212.509" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="66.650" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="162.104" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="128.350" y="181.225" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="43.724" y="215.050" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="50.270" y="111.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="6" town="Town06">
    <waypoint x="87.500" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="52.380" y="224.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="62.500" y="-4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="-4.950" y="145.893" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="7" town="Town06">
    <waypoint x="294.126" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="391.650" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="332.086" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="354.126" y="111.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="391.650" y="38.612" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="8" town="Town06">
    <waypoint x="56.125" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="21.335" y="7.491" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="128.350" y="26.858" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="39.125" y="108.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="49.864" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="9" town="Town06">
    <waypoint x="261.650" y="156.977" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="261.650" y="55.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="128.350" y="15.146" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="261.650" y="148.977" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="261.650" y="77.977" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="242.301" y="-1.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_3" type="S4">
        <trigger_point x="169.301" y="-1.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="10" town="Town06">
    <waypoint x="226.148" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="-4.950" y="34.669" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="195.148" y="-4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="91.148" y="-4.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="11" town="Town06">
    <waypoint x="388.350" y="19.948" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="453.350" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="503.514" y="2.540" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.349" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="388.350" y="73.948" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="340.534" y="-1.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="12" town="Town06">
    <waypoint x="189.814" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="128.350" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="128.350" y="173.809" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="168.814" y="-1.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="128.350" y="33.862" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="13" town="Town06">
    <waypoint x="518.350" y="184.854" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="325.000" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.150" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="512.268" y="205.554" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="364.385" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_2" type="S7">
        <trigger_point x="299.385" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="14" town="Town06">
    <waypoint x="518.350" y="36.304" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="501.097" y="215.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="94.633" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="518.350" y="128.304" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="511.383" y="206.703" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="15" town="Town06">
    <waypoint x="343.055" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="195.000" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="18.903" y="215.001" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="56.030" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="299.055" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="215.055" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="70.055" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_3" type="Jaywalker">
        <trigger_point x="1.650" y="48.295" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="16" town="Town06">
    <waypoint x="1.650" y="165.383" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="18.903" y="5.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="514.604" y="18.144" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="41.377" y="1.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="186.377" y="1.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="17" town="Town06">
    <waypoint x="343.074" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="453.350" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="439.173" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="402.074" y="111.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="481.074" y="111.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="515.050" y="167.125" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="18" town="Town06">
    <waypoint x="255.050" y="160.061" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="195.000" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="131.650" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="131.650" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="106.117" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="235.588" y="215.050" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="168.588" y="215.050" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="131.650" y="189.547" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_3" type="Jaywalker">
        <trigger_point x="131.650" y="92.547" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="19" town="Town06">
    <waypoint x="521.103" y="26.875" z="0.0" pitch="0.0" roll="0.0" yaw="-100.484" />
    <waypoint x="388.350" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="453.350" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="502.671" y="2.097" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="508.558" y="5.874" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="429.266" y="-1.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="388.350" y="74.410" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="521.650" y="75.649" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="20" town="Town06">
    <waypoint x="348.670" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="388.350" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="521.650" y="147.610" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="388.350" y="180.416" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="423.090" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="21" town="Town06">
    <waypoint x="264.950" y="155.695" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="264.950" y="55.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="423.292" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="264.950" y="148.695" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="307.654" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="22" town="Town06">
    <waypoint x="7.780" y="9.243" z="0.0" pitch="0.0" roll="0.0" yaw="133.128" />
    <waypoint x="69.363" y="221.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="-0.164" y="22.968" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="-1.650" y="156.823" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="10.415" y="213.276" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="23" town="Town06">
    <waypoint x="518.350" y="134.996" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="325.000" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="65.974" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="513.852" y="203.176" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="351.244" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="222.244" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="24" town="Town06">
    <waypoint x="480.246" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="325.000" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="29.640" y="214.846" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="467.246" y="215.050" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="222.246" y="215.050" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="105.246" y="215.050" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="25" town="Town06">
    <waypoint x="131.650" y="75.243" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="195.000" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="498.664" y="7.491" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="494.882" y="213.918" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="131.650" y="38.243" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="488.805" y="5.011" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="515.050" y="150.751" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="26" town="Town06">
    <waypoint x="312.849" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="453.350" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="488.060" y="215.028" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="431.849" y="111.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="515.050" y="144.896" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="27" town="Town06">
    <waypoint x="264.950" y="84.195" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="325.000" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="388.350" y="39.101" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="280.153" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="351.153" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="28" town="Town06">
    <waypoint x="75.592" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="128.350" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="21.336" y="212.509" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="4.950" y="91.402" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="95.592" y="111.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="128.350" y="181.341" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="44.612" y="215.050" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_3" type="Jaywalker">
        <trigger_point x="4.950" y="182.667" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="29" town="Town06">
    <waypoint x="323.237" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="264.950" y="165.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="264.950" y="56.495" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="264.950" y="148.887" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="30" town="Town06">
    <waypoint x="498.718" y="7.516" z="0.0" pitch="0.0" roll="0.0" yaw="24.244" />
    <waypoint x="453.350" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="391.650" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="258.350" y="55.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="304.308" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="425.921" y="108.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="363.496" y="-1.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="31" town="Town06">
    <waypoint x="255.050" y="139.043" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="195.000" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="131.650" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="193.350" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="255.050" y="205.400" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="198.607" y="215.050" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="131.650" y="145.564" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="255.050" y="139.239" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="32" town="Town06">
    <waypoint x="261.650" y="72.531" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="195.000" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="128.350" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="66.650" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="19.481" y="218.903" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="128.350" y="73.821" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="72.430" y="108.350" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="33" town="Town06">
    <waypoint x="286.274" y="224.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="505.917" y="219.897" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="505.918" y="0.104" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="371.785" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="298.274" y="224.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="519.629" y="206.374" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="524.950" y="44.333" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="34" town="Town06">
    <waypoint x="350.080" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="264.950" y="165.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="326.650" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="388.350" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="358.899" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="299.080" y="215.050" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="279.312" y="111.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="388.350" y="130.061" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="35" town="Town06">
    <waypoint x="388.350" y="149.204" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="503.513" y="217.460" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="453.350" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="388.350" y="169.367" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="388.350" y="181.204" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="421.881" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="484.881" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_3" type="S4">
        <trigger_point x="425.868" y="108.350" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="36" town="Town06">
    <waypoint x="1.650" y="168.637" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="18.903" y="5.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="337.516" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="32.124" y="1.664" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="277.124" y="1.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="37" town="Town06">
    <waypoint x="436.086" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="325.000" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-4.572" y="27.674" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="360.086" y="-4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="203.086" y="-4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="78.086" y="-4.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="38" town="Town06">
    <waypoint x="388.350" y="27.636" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="326.650" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="193.350" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="128.350" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="28.503" y="214.685" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="388.350" y="75.636" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="341.617" y="108.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="240.617" y="108.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_3" type="S4">
        <trigger_point x="165.617" y="108.350" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="39" town="Town06">
    <waypoint x="131.650" y="56.442" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="195.000" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="364.901" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="145.609" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_1" type="DoubleGreen">
        <trigger_point x="220.609" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="285.609" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
