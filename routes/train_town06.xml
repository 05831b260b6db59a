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
        <trigger_point x="128.350" y="181.859" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="1" town="Town06">
    <waypoint x="217.682" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="14.083" y="0.103" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="90.663" y="224.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="-1.004" y="16.161" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="-4.950" y="182.552" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="2" town="Town06">
    <waypoint x="391.650" y="54.963" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="498.664" y="7.491" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="434.704" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="391.650" y="38.963" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="515.002" y="31.402" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="515.050" y="126.401" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_3" type="Jaywalker">
        <trigger_point x="514.320" y="193.346" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="3" town="Town06">
    <waypoint x="131.650" y="152.961" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="66.650" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="21.335" y="7.491" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="128.350" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="66.650" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="1.008" y="200.303" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="37.697" y="108.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="128.350" y="74.689" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="-1.650" y="126.116" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="4" town="Town06">
    <waypoint x="42.981" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="-1.650" y="183.646" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="-1.650" y="40.595" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="5" town="Town06">
    <waypoint x="518.350" y="185.531" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="325.000" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.827" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="517.194" y="195.426" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="462.709" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="6" town="Town06">
    <waypoint x="264.950" y="160.329" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="264.950" y="55.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="388.350" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="326.650" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="193.350" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="128.350" y="160.849" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="351.022" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="7" town="Town06">
    <waypoint x="258.350" y="134.901" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="325.000" y="221.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="519.843" y="198.038" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="258.350" y="180.901" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="421.575" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="8" town="Town06">
    <waypoint x="224.602" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="14.083" y="0.103" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="14.082" y="219.896" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="152.570" y="224.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="-4.950" y="37.642" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="29.213" y="224.756" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="9" town="Town06">
    <waypoint x="337.177" y="224.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="505.917" y="219.897" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="505.918" y="0.104" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="301.512" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="511.013" y="216.380" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="483.112" y="-4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="372.112" y="-4.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="10" town="Town06">
    <waypoint x="20.834" y="215.892" z="0.0" pitch="0.0" roll="0.0" yaw="-157.423" />
    <waypoint x="107.119" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="1.650" y="175.746" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="1.650" y="67.746" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="11" town="Town06">
    <waypoint x="188.799" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="501.097" y="4.999" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="501.097" y="215.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="361.185" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="220.799" y="1.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="506.715" y="8.629" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="475.018" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="12" town="Town06">
    <waypoint x="415.653" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="438.875" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="436.653" y="1.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="506.191" y="8.212" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="518.350" y="160.413" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="13" town="Town06">
    <waypoint x="47.475" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="18.903" y="5.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="159.548" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="26.522" y="217.672" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="64.302" y="1.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="14" town="Town06">
    <waypoint x="317.747" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="498.664" y="7.491" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="498.665" y="212.509" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="391.650" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="391.650" y="84.524" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="514.608" y="28.060" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="496.589" y="213.355" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="15" town="Town06">
    <waypoint x="365.767" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="195.000" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="59.228" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="347.767" y="-4.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="16" town="Town06">
    <waypoint x="208.621" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="499.492" y="7.887" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="326.621" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="422.621" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="17" town="Town06">
    <waypoint x="518.350" y="153.640" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="325.000" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="1.650" y="168.853" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="490.592" y="218.142" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="96.600" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="18" town="Town06">
    <waypoint x="189.581" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="-4.950" y="84.548" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="78.581" y="-4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="18.925" y="-2.242" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="19" town="Town06">
    <waypoint x="437.088" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="388.350" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="388.350" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="503.513" y="217.460" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="417.902" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="521.650" y="51.471" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="496.761" y="-0.245" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="20" town="Town06">
    <waypoint x="388.350" y="153.902" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="503.513" y="217.460" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="474.494" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="388.350" y="180.902" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="510.838" y="212.142" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="521.650" y="149.134" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="21" town="Town06">
    <waypoint x="264.950" y="50.874" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="325.000" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="477.154" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="416.478" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="22" town="Town06">
    <waypoint x="284.424" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="453.350" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="503.514" y="2.540" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="349.104" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="481.424" y="111.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="496.974" y="-0.178" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="23" town="Town06">
    <waypoint x="391.650" y="55.711" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="498.664" y="7.491" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="453.350" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="287.132" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="391.650" y="37.711" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="515.050" y="71.674" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="352.277" y="108.350" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="24" town="Town06">
    <waypoint x="131.650" y="74.033" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="16.487" y="2.540" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="66.650" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="193.350" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="261.650" y="66.570" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="-0.167" y="22.980" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_1" type="S8">
        <trigger_point x="221.510" y="111.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="25" town="Town06">
    <waypoint x="506.327" y="4.243" z="0.0" pitch="0.0" roll="0.0" yaw="-145.972" />
    <waypoint x="291.850" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="461.502" y="-1.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="368.502" y="-1.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="26" town="Town06">
    <waypoint x="204.953" y="221.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="221.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="391.650" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="326.650" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="212.566" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="391.650" y="145.372" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="324.108" y="108.350" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="27" town="Town06">
    <waypoint x="8.542" y="206.610" z="0.0" pitch="0.0" roll="0.0" yaw="-129.117" />
    <waypoint x="18.903" y="5.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="482.061" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="30.654" y="1.741" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="408.652" y="1.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="28" town="Town06">
    <waypoint x="286.002" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="501.097" y="4.999" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="455.627" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="325.002" y="1.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="518.349" y="33.266" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="518.350" y="126.266" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="29" town="Town06">
    <waypoint x="348.281" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="195.000" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="18.903" y="215.001" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="95.094" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="299.281" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="2.052" y="191.985" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="16.611" y="6.278" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="30" town="Town06">
    <waypoint x="388.350" y="22.435" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="453.350" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="498.665" y="212.509" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="264.950" y="161.603" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="388.350" y="38.435" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="483.212" y="215.050" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="31" town="Town06">
    <waypoint x="34.028" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="131.650" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="503.628" y="10.412" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="94.028" y="111.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="417.339" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="32" town="Town06">
    <waypoint x="336.271" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="264.950" y="55.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.927" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="299.271" y="108.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="280.131" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="33" town="Town06">
    <waypoint x="350.560" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="195.000" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="131.650" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="131.650" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.953" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="326.560" y="215.050" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="168.560" y="215.050" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="34" town="Town06">
    <waypoint x="293.939" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="498.664" y="7.491" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="508.317" y="205.228" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="316.939" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="515.050" y="40.242" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="515.050" y="129.242" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="35" town="Town06">
    <waypoint x="321.826" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="195.000" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="18.903" y="215.001" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="100.249" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="1.650" y="178.506" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="34.255" y="1.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="36" town="Town06">
    <waypoint x="234.088" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="21.336" y="212.509" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="11.702" y="14.749" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="216.088" y="215.050" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="17.629" y="210.460" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="4.950" y="87.788" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="37" town="Town06">
    <waypoint x="-1.650" y="162.092" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="186.193" y="221.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="-1.650" y="176.092" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="29.673" y="221.489" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="38" town="Town06">
    <waypoint x="264.950" y="47.955" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="325.000" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="388.350" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="388.350" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="521.650" y="147.162" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="264.950" y="38.955" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="421.116" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="496.973" y="220.180" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="39" town="Town06">
    <waypoint x="180.607" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="16.487" y="2.540" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-1.650" y="128.165" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="-0.116" y="22.816" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
