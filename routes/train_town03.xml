<routes>
  <route id="0" town="Town03">
    <waypoint x="101.750" y="102.877" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="101.750" y="-62.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-123.250" y="0.378" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="101.750" y="42.877" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_1" type="DoubleGreen">
        <trigger_point x="101.750" y="-82.123" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="-18.314" y="-123.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="-115.395" y="-75.299" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="1" town="Town03">
    <waypoint x="127.810" y="368.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="368.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="368.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="503.484" y="349.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="535.250" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="598.445" y="264.316" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="613.250" y="362.943" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="505.017" y="346.589" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_1" type="S9">
        <trigger_point x="508.750" y="282.143" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="555.842" y="241.810" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_3" type="S3">
        <trigger_point x="608.880" y="287.828" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="2" town="Town03">
    <waypoint x="224.108" y="368.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="368.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="503.484" y="349.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="535.250" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="598.445" y="264.316" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="606.243" y="438.098" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="507.726" y="338.827" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="610.704" y="308.873" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="613.250" y="372.584" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="3" town="Town03">
    <waypoint x="498.250" y="70.902" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="498.250" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="535.250" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="598.445" y="264.316" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="613.250" y="394.983" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="498.250" y="197.902" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="598.151" y="264.126" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="4" town="Town03">
    <waypoint x="361.489" y="-8.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="250.000" y="-8.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="150.000" y="-8.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.750" y="-62.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="151.381" y="-113.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
  </route>
  <route id="5" town="Town03">
    <waypoint x="153.238" y="-8.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="108.750" y="-62.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="315.143" y="-113.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="143.238" y="-8.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="153.738" y="-113.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="216.738" y="-113.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="6" town="Town03">
    <waypoint x="149.015" y="-8.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="108.750" y="-62.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="593.221" y="-90.330" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="143.015" y="-8.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="121.948" y="-113.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="7" town="Town03">
    <waypoint x="142.892" y="118.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="101.750" y="63.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="101.750" y="-62.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="79.232" y="-123.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="101.750" y="42.906" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="8" town="Town03">
    <waypoint x="-8.750" y="176.903" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="-3.484" y="349.499" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="150.000" y="368.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="267.985" y="368.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="24.881" y="368.407" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="9" town="Town03">
    <waypoint x="505.250" y="41.265" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="350.000" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="138.903" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="492.675" y="3.014" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_1" type="S7">
        <trigger_point x="242.630" y="-5.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="10" town="Town03">
    <waypoint x="134.259" y="8.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="8.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="8.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="398.250" y="63.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="398.250" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="311.500" y="238.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="357.259" y="8.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="398.250" y="204.247" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="11" town="Town03">
    <waypoint x="373.743" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="298.250" y="63.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="121.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="398.250" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="398.250" y="296.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="318.500" y="351.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="298.250" y="84.447" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="12" town="Town03">
    <waypoint x="374.023" y="354.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="250.000" y="354.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="150.000" y="354.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="81.231" y="354.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
  </route>
  <route id="13" town="Town03">
    <waypoint x="94.750" y="-97.449" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="150.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="492.970" y="20.789" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="494.750" y="168.219" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="94.750" y="-82.449" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="494.750" y="43.351" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="14" town="Town03">
    <waypoint x="345.933" y="361.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="401.750" y="296.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="401.750" y="155.591" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="356.933" y="361.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_1" type="S7">
        <trigger_point x="401.750" y="275.878" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="15" town="Town03">
    <waypoint x="72.806" y="118.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="9.796" y="23.422" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="150.000" y="8.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="8.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="367.908" y="8.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="42.806" y="118.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="12.792" y="17.537" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_2" type="DoubleGreen">
        <trigger_point x="157.944" y="8.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="16" town="Town03">
    <waypoint x="124.975" y="365.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="365.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="365.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="500.904" y="346.952" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="505.250" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="505.250" y="80.506" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="504.239" y="338.363" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="17" town="Town03">
    <waypoint x="364.711" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="250.000" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="150.000" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="28.204" y="-5.202" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="142.711" y="-5.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="18" town="Town03">
    <waypoint x="420.446" y="-126.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="-126.750" y="-24.813" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="364.446" y="-126.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_1" type="DoubleGreen">
        <trigger_point x="139.446" y="-126.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="19" town="Town03">
    <waypoint x="301.280" y="-123.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="-44.997" y="-123.100" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="287.280" y="-123.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="210.280" y="-123.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_2" type="S7">
        <trigger_point x="139.280" y="-123.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="27.280" y="-123.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="20" town="Town03">
    <waypoint x="108.750" y="-31.990" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="599.760" y="-82.359" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="108.750" y="-81.990" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="321.970" y="-113.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="538.970" y="-113.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="21" town="Town03">
    <waypoint x="101.750" y="53.469" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="101.750" y="-62.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-112.899" y="-80.200" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="101.750" y="-81.531" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="43.280" y="-123.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="-41.720" y="-123.231" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="22" town="Town03">
    <waypoint x="169.059" y="351.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="101.750" y="296.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="146.500" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="201.750" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="146.500" y="118.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="98.250" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="48.833" y="238.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="156.908" y="241.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="23" town="Town03">
    <waypoint x="205.250" y="177.998" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="205.250" y="60.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="150.000" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="41.284" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
  </route>
  <route id="24" town="Town03">
    <waypoint x="298.250" y="155.689" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="350.000" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="398.250" y="296.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="457.108" y="361.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="298.250" y="165.689" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="398.250" y="317.868" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="25" town="Town03">
    <waypoint x="144.742" y="368.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="368.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="368.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="503.484" y="349.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="508.750" y="185.340" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="504.979" y="346.668" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_1" type="S7">
        <trigger_point x="508.750" y="282.230" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="26" town="Town03">
    <waypoint x="194.750" y="159.300" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="194.750" y="300.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="365.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="365.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="505.250" y="327.117" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="194.750" y="317.300" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="425.990" y="365.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="27" town="Town03">
    <waypoint x="330.476" y="361.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="498.299" y="344.391" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="501.750" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="446.500" y="118.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="398.250" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="438.722" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="501.750" y="314.257" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_1" type="S8">
        <trigger_point x="398.250" y="205.124" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="28" town="Town03">
    <waypoint x="198.250" y="40.744" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="198.250" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="198.250" y="330.724" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="198.250" y="259.744" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="29" town="Town03">
    <waypoint x="501.184" y="13.569" z="0.0" pitch="0.0" roll="0.0" yaw="-118.058" />
    <waypoint x="350.000" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="150.000" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-5.250" y="91.241" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="243.273" y="-5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="61.273" y="-5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="-2.248" y="15.780" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="30" town="Town03">
    <waypoint x="191.250" y="306.582" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="150.000" y="351.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="9.797" y="336.579" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="53.500" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="101.750" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="146.500" y="121.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="191.250" y="172.637" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="8.750" y="282.516" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_1" type="S9">
        <trigger_point x="101.750" y="156.338" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="31" town="Town03">
    <waypoint x="401.750" y="217.040" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="446.500" y="121.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="491.250" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="490.204" y="336.578" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="401.750" y="296.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="384.625" y="238.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="401.750" y="195.040" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_1" type="S7">
        <trigger_point x="491.250" y="197.926" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="479.004" y="349.240" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="32" town="Town03">
    <waypoint x="243.726" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="492.970" y="20.789" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="494.750" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="493.112" y="338.848" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="493.479" y="22.188" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="494.750" y="259.052" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="33" town="Town03">
    <waypoint x="356.404" y="118.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="253.500" y="118.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="198.250" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="253.500" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="298.250" y="296.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="239.507" y="351.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="264.975" y="241.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="34" town="Town03">
    <waypoint x="194.750" y="33.453" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="194.750" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="194.750" y="300.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="232.035" y="365.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="194.750" y="49.453" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="35" town="Town03">
    <waypoint x="501.750" y="91.780" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="350.000" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="298.250" y="63.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="264.513" y="118.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="501.750" y="80.780" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="498.169" y="15.355" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="298.250" y="84.543" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="36" town="Town03">
    <waypoint x="149.478" y="-8.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="-3.484" y="10.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-8.750" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="81.500" y="368.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="143.478" y="-8.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="-8.750" y="41.483" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="-8.750" y="324.483" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="37" town="Town03">
    <waypoint x="473.643" y="350.933" z="0.0" pitch="0.0" roll="0.0" yaw="170.283" />
    <waypoint x="350.000" y="351.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="301.750" y="268.748" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="301.750" y="340.674" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="38" town="Town03">
    <waypoint x="243.577" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="492.970" y="20.789" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="494.750" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="462.150" y="354.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="494.750" y="34.836" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="494.750" y="298.836" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="39" town="Town03">
    <waypoint x="-1.750" y="43.004" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="-1.750" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="53.500" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="98.250" y="296.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="150.000" y="361.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="361.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="301.750" y="336.685" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="64.192" y="241.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
