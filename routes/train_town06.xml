<routes>
  <route id="0" town="Town06">
    <waypoint x="27.162" y="221.154" z="0.0" pitch="0.0" roll="0.0" yaw="10.063" />
    <waypoint x="131.650" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="192.675" y="165.194" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="221.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="449.072" y="221.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="92.134" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="177.249" y="152.141" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="1" town="Town06">
    <waypoint x="174.446" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.194" y="57.325" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="388.350" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="503.513" y="217.460" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="506.419" y="4.305" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="333.016" y="63.944" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="388.350" y="180.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="449.302" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_3" type="Jaywalker">
        <trigger_point x="521.650" y="91.121" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="2" town="Town06">
    <waypoint x="479.328" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="501.097" y="215.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="111.924" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="491.314" y="1.951" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="504.155" y="213.239" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="219.152" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="3" town="Town06">
    <waypoint x="258.350" y="30.232" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="326.650" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="391.650" y="53.410" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="258.350" y="71.232" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="286.908" y="111.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="4" town="Town06">
    <waypoint x="336.231" y="221.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="503.513" y="217.460" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="437.834" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="466.231" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="521.650" y="175.193" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="521.650" y="91.193" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="505.585" y="3.758" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="5" town="Town06">
    <waypoint x="352.884" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="195.000" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.216" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="298.884" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="218.884" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="6" town="Town06">
    <waypoint x="349.736" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="195.000" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="16.487" y="2.540" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.765" y="116.793" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="235.736" y="-1.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="-1.581" y="30.842" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="7" town="Town06">
    <waypoint x="258.350" y="168.327" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="325.000" y="221.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="391.650" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="375.204" y="95.319" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="325.002" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="391.650" y="145.323" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="8" town="Town06">
    <waypoint x="391.650" y="82.713" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="325.000" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="196.281" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="391.650" y="38.713" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="329.037" y="-1.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="9" town="Town06">
    <waypoint x="321.314" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="195.000" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="14.083" y="0.103" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="115.400" y="224.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="75.314" y="-4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="-3.659" y="23.191" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="10" town="Town06">
    <waypoint x="202.054" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="1.650" y="147.425" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="80.054" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="17.732" y="214.379" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="11" town="Town06">
    <waypoint x="128.350" y="24.976" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="193.350" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="255.050" y="165.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="131.650" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="131.650" y="38.051" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="179.240" y="111.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="255.050" y="181.291" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="12" town="Town06">
    <waypoint x="189.814" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="-4.950" y="46.528" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="113.814" y="-4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="50.814" y="-4.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="13" town="Town06">
    <waypoint x="518.329" y="188.111" z="0.0" pitch="0.0" roll="0.0" yaw="92.451" />
    <waypoint x="325.000" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="80.356" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="457.129" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="365.129" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_2" type="DoubleGreen">
        <trigger_point x="299.129" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="236.129" y="218.350" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="14" town="Town06">
    <waypoint x="161.656" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="261.650" y="55.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="16.487" y="2.540" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="58.693" y="119.285" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="261.650" y="70.668" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="108.992" y="-1.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="14.931" y="3.436" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_3" type="S4">
        <trigger_point x="-1.650" y="70.584" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="15" town="Town06">
    <waypoint x="47.328" y="113.668" z="0.0" pitch="0.0" roll="0.0" yaw="-165.350" />
    <waypoint x="16.486" y="217.460" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="131.650" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="131.650" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="306.370" y="41.398" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="-1.650" y="168.748" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="65.325" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="131.650" y="39.000" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_3" type="Jaywalker">
        <trigger_point x="160.048" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="16" town="Town06">
    <waypoint x="217.411" y="186.124" z="0.0" pitch="0.0" roll="0.0" yaw="40.236" />
    <waypoint x="325.000" y="221.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="503.513" y="217.460" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="492.213" y="-1.254" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="228.861" y="195.813" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="301.658" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="405.658" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="17" town="Town06">
    <waypoint x="341.784" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="388.350" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="327.325" y="54.806" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-1.650" y="41.790" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="350.784" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="367.926" y="89.161" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="244.931" y="-1.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="18" town="Town06">
    <waypoint x="57.486" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="21.335" y="7.491" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="292.974" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="24.615" y="213.766" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="10.811" y="15.845" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="189.403" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="19" town="Town06">
    <waypoint x="261.650" y="182.279" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="193.350" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="128.350" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="33.810" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="261.650" y="149.279" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="210.603" y="108.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="128.350" y="180.662" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="93.287" y="215.050" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="20" town="Town06">
    <waypoint x="450.150" y="103.882" z="0.0" pitch="0.0" roll="0.0" yaw="-5.369" />
    <waypoint x="503.514" y="2.540" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="171.659" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="481.567" y="108.748" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="501.952" y="1.743" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="361.458" y="-1.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_3" type="S7">
        <trigger_point x="299.458" y="-1.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="21" town="Town06">
    <waypoint x="33.215" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="-0.059" />
    <waypoint x="128.350" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="66.650" y="116.321" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="16.486" y="217.460" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="131.650" y="157.704" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="60.215" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="128.350" y="74.265" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="38.420" y="111.248" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="-1.650" y="134.978" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="22" town="Town06">
    <waypoint x="519.137" y="207.182" z="0.0" pitch="0.0" roll="0.0" yaw="-57.906" />
    <waypoint x="505.918" y="0.104" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="154.440" y="-4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="524.950" y="175.279" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="524.950" y="53.279" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="457.886" y="-4.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="23" town="Town06">
    <waypoint x="-4.950" y="135.852" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="149.652" y="224.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="-4.950" y="160.852" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="44.245" y="224.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="24" town="Town06">
    <waypoint x="191.174" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="474.701" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="295.174" y="1.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="409.174" y="1.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="25" town="Town06">
    <waypoint x="388.350" y="154.501" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="521.650" y="183.292" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="388.350" y="180.501" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="436.177" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="26" town="Town06">
    <waypoint x="32.341" y="1.658" z="0.0" pitch="0.0" roll="0.0" yaw="-1.644" />
    <waypoint x="195.000" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="298.414" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="67.341" y="1.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="150.341" y="1.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_2" type="DoubleGreen">
        <trigger_point x="222.341" y="1.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="27" town="Town06">
    <waypoint x="128.350" y="144.757" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="195.000" y="221.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="221.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="503.513" y="217.460" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="515.848" y="13.810" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="128.350" y="180.757" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="521.650" y="184.990" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="521.650" y="84.990" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="28" town="Town06">
    <waypoint x="264.950" y="190.329" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="326.650" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="453.350" y="103.678" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="433.254" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="264.950" y="149.329" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="304.720" y="111.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="448.880" y="104.015" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="521.606" y="31.313" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="29" town="Town06">
    <waypoint x="230.716" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="21.336" y="212.509" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="66.650" y="119.623" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="131.650" y="95.186" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="82.716" y="215.050" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="24.271" y="111.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="94.762" y="113.839" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="30" town="Town06">
    <waypoint x="324.204" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="498.664" y="7.491" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="498.665" y="212.509" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="361.892" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="461.204" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="509.378" y="203.910" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="31" town="Town06">
    <waypoint x="376.216" y="96.175" z="0.0" pitch="0.0" roll="0.0" yaw="-139.764" />
    <waypoint x="258.350" y="55.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="326.650" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="388.350" y="148.878" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="356.368" y="79.381" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_1" type="S8">
        <trigger_point x="290.717" y="23.830" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_2" type="DoubleGreen">
        <trigger_point x="258.350" y="71.222" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="328.899" y="111.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="32" town="Town06">
    <waypoint x="45.598" y="218.350" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="60.638" y="1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="20.918" y="215.927" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="1.650" y="87.837" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="33" town="Town06">
    <waypoint x="355.362" y="108.350" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="258.350" y="165.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="325.000" y="221.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="503.513" y="217.460" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="432.559" y="104.203" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="299.362" y="108.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="258.350" y="136.314" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="321.990" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_3" type="Jaywalker">
        <trigger_point x="452.990" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="34" town="Town06">
    <waypoint x="443.620" y="101.494" z="0.0" pitch="0.0" roll="0.0" yaw="169.236" />
    <waypoint x="327.325" y="54.806" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="258.350" y="55.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="326.650" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="391.650" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="303.687" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="291.070" y="24.128" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="258.350" y="31.760" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="354.437" y="111.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_3" type="Jaywalker">
        <trigger_point x="364.622" y="-1.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="35" town="Town06">
    <waypoint x="322.518" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="388.350" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="503.513" y="217.460" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="421.601" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="354.518" y="111.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="473.946" y="221.650" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="521.650" y="175.478" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="36" town="Town06">
    <waypoint x="92.108" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="16.486" y="217.460" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="131.650" y="163.350" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="193.350" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="255.050" y="161.084" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="131.650" y="198.278" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="220.466" y="111.650" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="37" town="Town06">
    <waypoint x="363.080" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="194.806" y="162.675" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="131.650" y="61.573" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="299.080" y="215.050" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="227.845" y="190.631" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="158.377" y="131.850" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="38" town="Town06">
    <waypoint x="205.784" y="111.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="255.050" y="165.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="195.000" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.876" y="215.050" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="255.050" y="180.833" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="213.819" y="215.050" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="39" town="Town06">
    <waypoint x="341.732" y="4.950" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="388.350" y="56.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="327.325" y="54.806" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="199.587" y="-1.650" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="350.732" y="4.950" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="380.182" y="99.531" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="314.531" y="43.980" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
