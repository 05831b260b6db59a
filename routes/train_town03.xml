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
      <scenario name="S6_0" type="S6">
        <trigger_point x="458.810" y="368.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_1" type="S9">
        <trigger_point x="508.750" y="283.053" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="554.929" y="241.777" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_3" type="S3">
        <trigger_point x="608.880" y="287.806" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="2" town="Town03">
    <waypoint x="101.750" y="88.681" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="101.750" y="-62.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="12.577" y="-123.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="101.750" y="42.681" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="101.750" y="-53.319" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="82.490" y="-123.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="3" town="Town03">
    <waypoint x="274.279" y="-8.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="150.000" y="-8.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.750" y="-62.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="299.329" y="-113.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="243.279" y="-8.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="108.750" y="-21.709" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="108.750" y="-81.709" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="189.697" y="-113.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="4" town="Town03">
    <waypoint x="108.750" y="-26.172" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="483.460" y="-113.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="108.750" y="-82.172" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="407.159" y="-113.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="5" town="Town03">
    <waypoint x="153.238" y="-8.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="108.750" y="-62.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="315.143" y="-113.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="143.238" y="-8.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="108.750" y="-45.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="153.738" y="-113.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="6" town="Town03">
    <waypoint x="177.719" y="-126.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="-110.665" y="-90.317" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="138.719" y="-126.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="70.719" y="-126.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="7" town="Town03">
    <waypoint x="101.750" y="-45.567" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="-105.748" y="-91.064" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="101.750" y="-81.567" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="41.244" y="-123.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="8" town="Town03">
    <waypoint x="398.250" y="264.957" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="350.000" y="351.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="301.750" y="296.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="446.500" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="501.750" y="153.588" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="343.061" y="351.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="337.908" y="241.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="9" town="Town03">
    <waypoint x="265.741" y="354.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="150.000" y="354.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="7.030" y="339.211" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="5.250" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="5.250" y="32.928" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="173.741" y="354.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="5.250" y="321.612" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="10" town="Town03">
    <waypoint x="-5.250" y="155.961" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="-0.904" y="346.951" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="150.000" y="365.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="365.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="381.500" y="365.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="-5.250" y="324.961" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_1" type="DoubleGreen">
        <trigger_point x="156.595" y="365.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="11" town="Town03">
    <waypoint x="227.870" y="368.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="368.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="508.750" y="258.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="423.870" y="368.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="493.197" y="361.037" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="12" town="Town03">
    <waypoint x="498.250" y="186.511" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="495.660" y="341.811" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="358.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="358.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="150.000" y="358.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="11.299" y="351.171" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="498.250" y="196.511" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="498.250" y="277.511" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="491.123" y="348.757" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="272.860" y="358.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="13" town="Town03">
    <waypoint x="151.382" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="-0.904" y="13.048" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-5.250" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-5.250" y="275.792" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="66.382" y="-5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="-0.873" y="12.992" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="-5.250" y="167.252" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="14" town="Town03">
    <waypoint x="144.728" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="422.043" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="227.728" y="5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="325.728" y="5.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="15" town="Town03">
    <waypoint x="301.750" y="218.113" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="253.500" y="118.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="173.306" y="118.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="301.750" y="191.113" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="280.922" y="118.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="16" town="Town03">
    <waypoint x="238.072" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="298.250" y="296.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="351.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="208.750" y="300.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="208.750" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="208.750" y="58.105" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="265.072" y="241.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="298.250" y="317.056" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="267.961" y="351.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="208.750" y="196.980" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="17" town="Town03">
    <waypoint x="191.250" y="292.991" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="150.000" y="351.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="101.750" y="296.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="53.500" y="238.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-1.750" y="317.860" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="191.250" y="316.991" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="101.750" y="311.046" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="71.855" y="238.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="18" town="Town03">
    <waypoint x="98.250" y="284.895" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="150.000" y="361.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="201.750" y="296.915" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="157.084" y="361.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="19" town="Town03">
    <waypoint x="105.250" y="-58.272" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="-126.750" y="110.446" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="105.250" y="-82.272" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="52.038" y="-126.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="-126.442" y="-47.294" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="20" town="Town03">
    <waypoint x="105.250" y="-41.652" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="-58.758" y="-124.697" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="105.250" y="-81.652" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="49.658" y="-126.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="21" town="Town03">
    <waypoint x="191.250" y="180.806" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="146.500" y="238.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="53.500" y="238.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="21.410" y="360.564" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="191.250" y="196.806" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="87.206" y="238.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="-1.750" y="306.984" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="22" town="Town03">
    <waypoint x="469.302" y="118.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="398.250" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="446.500" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="535.250" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="598.445" y="264.316" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="545.138" y="473.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="398.250" y="146.891" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_1" type="S7">
        <trigger_point x="457.083" y="241.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="599.671" y="448.437" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="23" town="Town03">
    <waypoint x="237.913" y="368.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="368.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="503.484" y="349.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="535.250" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="598.445" y="264.316" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="613.250" y="393.931" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="457.913" y="368.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="508.432" y="334.937" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="580.400" y="254.547" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="609.122" y="301.895" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="24" town="Town03">
    <waypoint x="363.650" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="298.250" y="63.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="121.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="446.500" y="121.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="498.300" y="15.610" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="326.503" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="363.730" y="121.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="501.750" y="72.080" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="478.830" y="-0.495" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="25" town="Town03">
    <waypoint x="8.750" y="180.027" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="53.500" y="121.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="98.250" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="71.815" y="238.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="26.955" y="121.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="98.250" y="143.938" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_2" type="S9">
        <trigger_point x="98.250" y="203.938" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="26" town="Town03">
    <waypoint x="250.818" y="368.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="368.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="503.484" y="349.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="508.750" y="171.586" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="321.818" y="368.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="491.522" y="362.221" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="27" town="Town03">
    <waypoint x="5.250" y="203.345" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="7.029" y="20.790" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="150.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="335.112" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="5.250" y="190.345" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="8.418" y="17.889" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="128.783" y="5.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="28" town="Town03">
    <waypoint x="155.326" y="238.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="98.250" y="296.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="150.000" y="361.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="201.750" y="300.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="201.750" y="184.245" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="136.326" y="238.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="98.250" y="282.867" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="127.057" y="361.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="29" town="Town03">
    <waypoint x="401.750" y="210.135" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="401.750" y="63.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="491.250" y="101.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="401.750" y="156.135" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="430.851" y="8.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="30" town="Town03">
    <waypoint x="398.250" y="182.958" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="446.500" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="535.250" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="598.445" y="264.316" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="613.250" y="334.384" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="398.250" y="203.958" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="539.148" y="241.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="31" town="Town03">
    <waypoint x="494.750" y="148.399" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="492.971" y="339.210" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="354.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="274.144" y="354.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="494.750" y="197.399" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="494.750" y="280.399" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="375.473" y="354.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="32" town="Town03">
    <waypoint x="250.827" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="150.000" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-0.904" y="13.048" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-5.250" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="65.353" y="365.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="242.827" y="-5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="59.827" y="-5.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="33" town="Town03">
    <waypoint x="132.717" y="1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="495.660" y="18.187" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="498.250" y="177.610" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="231.717" y="1.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="318.717" y="1.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="480.462" y="3.761" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="34" town="Town03">
    <waypoint x="258.255" y="121.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="301.750" y="63.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="198.250" y="60.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="231.476" y="121.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="264.255" y="121.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="301.750" y="85.552" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_2" type="DoubleGreen">
        <trigger_point x="243.364" y="-1.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_3" type="Jaywalker">
        <trigger_point x="198.250" y="26.826" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="35" town="Town03">
    <waypoint x="208.750" y="313.287" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="253.500" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="298.250" y="296.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="258.731" y="351.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="208.750" y="283.287" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="230.701" y="241.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="298.250" y="287.689" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="36" town="Town03">
    <waypoint x="201.750" y="298.793" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="201.750" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="146.500" y="118.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="101.750" y="108.400" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="201.750" y="162.793" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="167.603" y="118.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="37" town="Town03">
    <waypoint x="501.750" y="212.291" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="446.500" y="118.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="398.250" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="335.375" y="238.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="501.750" y="163.291" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="473.101" y="118.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="38" town="Town03">
    <waypoint x="494.273" y="344.448" z="0.0" pitch="0.0" roll="0.0" yaw="120.922" />
    <waypoint x="350.000" y="358.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="358.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="150.000" y="358.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="1.750" y="276.640" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="379.204" y="358.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_1" type="S7">
        <trigger_point x="243.204" y="358.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="77.204" y="358.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_3" type="S3">
        <trigger_point x="13.357" y="352.825" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="39" town="Town03">
    <waypoint x="124.812" y="361.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="250.000" y="361.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="301.750" y="296.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="350.000" y="241.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="401.750" y="180.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="446.233" y="121.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="256.812" y="361.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="333.982" y="241.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
