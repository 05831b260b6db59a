<routes>
  <route id="0" town="Town05">
    <waypoint x="108.250" y="327.560" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="165.000" y="401.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="401.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="441.750" y="315.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="108.250" y="360.560" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="364.250" y="401.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="438.872" y="383.204" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="1" town="Town05">
    <waypoint x="57.221" y="405.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="405.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="214.750" y="486.196" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="181.221" y="405.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="2" town="Town05">
    <waypoint x="111.750" y="251.813" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="165.000" y="205.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="205.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="385.000" y="205.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="434.750" y="234.172" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="180.675" y="205.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="3" town="Town05">
    <waypoint x="428.976" y="4.547" z="0.0" pitch="0.0" roll="0.0" yaw="-143.686" />
    <waypoint x="328.250" y="51.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="328.250" y="185.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="400.338" y="-1.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_1" type="S7">
        <trigger_point x="328.250" y="64.353" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="4" town="Town05">
    <waypoint x="108.250" y="322.584" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="16.368" y="390.656" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="29.369" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="5.250" y="339.098" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="5" town="Town05">
    <waypoint x="388.290" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="275.000" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.250" y="-55.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="427.454" y="-103.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="299.182" y="-103.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="6" town="Town05">
    <waypoint x="252.706" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="331.750" y="251.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="198.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="141.788" y="198.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="331.750" y="239.101" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="203.411" y="198.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="7" town="Town05">
    <waypoint x="155.438" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="108.250" y="51.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="148.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="53.223" y="194.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="149.438" y="-1.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="8" town="Town05">
    <waypoint x="221.750" y="171.800" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="221.750" y="50.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="221.750" y="-55.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="175.915" y="-113.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="221.750" y="39.800" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="9" town="Town05">
    <waypoint x="274.020" y="401.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="331.750" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="331.750" y="265.959" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="290.020" y="401.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="10" town="Town05">
    <waypoint x="168.376" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="214.750" y="350.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="214.750" y="455.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.653" y="503.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="214.750" y="471.862" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="159.653" y="503.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="73.653" y="503.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="11" town="Town05">
    <waypoint x="282.279" y="394.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="225.250" y="350.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.601" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="259.279" y="394.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="12" town="Town05">
    <waypoint x="379.157" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="276.750" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.250" y="272.618" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
  </route>
  <route id="13" town="Town05">
    <waypoint x="79.369" y="198.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="-1.750" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="75.926" y="401.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="-1.750" y="324.322" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="3.395" y="387.322" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="14" town="Town05">
    <waypoint x="277.929" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="225.250" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="205.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="328.250" y="253.782" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="290.538" y="205.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="15" town="Town05">
    <waypoint x="221.750" y="149.940" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="221.750" y="50.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="162.803" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="221.750" y="139.940" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="16" town="Town05">
    <waypoint x="41.052" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="16.368" y="390.656" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="56.750" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="143.059" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="108.250" y="361.035" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="5.395" y="372.610" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="17" town="Town05">
    <waypoint x="225.250" y="52.134" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="225.250" y="-55.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="409.096" y="-103.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="225.250" y="39.134" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="252.352" y="-103.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="18" town="Town05">
    <waypoint x="174.819" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="8.850" y="1.802" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-5.250" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-5.250" y="234.654" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="-0.792" y="12.853" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="19" town="Town05">
    <waypoint x="298.009" y="98.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="225.250" y="50.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.250" y="-55.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="273.828" y="-103.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="286.009" y="98.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_1" type="DoubleGreen">
        <trigger_point x="225.250" y="39.529" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="20" town="Town05">
    <waypoint x="328.250" y="133.553" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="385.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="471.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="530.797" y="224.971" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="543.250" y="439.211" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="328.250" y="160.553" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="538.843" y="257.062" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="21" town="Town05">
    <waypoint x="-5.250" y="154.706" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="-5.250" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="53.953" y="405.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="-5.250" y="160.706" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="-5.250" y="343.706" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="22" town="Town05">
    <waypoint x="439.032" y="389.989" z="0.0" pitch="0.0" roll="0.0" yaw="-55.722" />
    <waypoint x="445.250" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="471.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="536.229" y="231.057" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="445.250" y="367.253" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="445.250" y="239.253" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="476.235" y="201.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="23" town="Town05">
    <waypoint x="48.833" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="79.506" y="394.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="73.833" y="301.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="24" town="Town05">
    <waypoint x="214.750" y="-76.944" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="165.000" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="43.578" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="214.750" y="-39.944" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="25" town="Town05">
    <waypoint x="445.250" y="260.807" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="445.250" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="445.250" y="62.684" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="445.250" y="239.807" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="26" town="Town05">
    <waypoint x="169.741" y="394.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="111.750" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="111.750" y="271.046" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="149.741" y="394.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="27" town="Town05">
    <waypoint x="168.184" y="1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="427.262" y="7.640" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="353.184" y="1.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="28" town="Town05">
    <waypoint x="147.194" y="405.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="214.750" y="455.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-70.300" y="499.228" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="180.194" y="405.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="58.334" y="503.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="29" town="Town05">
    <waypoint x="45.645" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="-5.250" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-5.250" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-5.250" y="352.925" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="35.645" y="-5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="-5.250" y="30.989" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="30" town="Town05">
    <waypoint x="5.250" y="261.135" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="55.000" y="205.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="251.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="36.522" y="394.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="108.250" y="361.339" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="31" town="Town05">
    <waypoint x="441.750" y="162.972" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="428.651" y="4.308" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="328.250" y="51.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="276.750" y="98.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.250" y="83.881" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="413.627" y="-1.538" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
