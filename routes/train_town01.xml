<routes>
  <route id="0" town="Town01">
    <waypoint x="364.875" y="38.760" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="180.000" y="-4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="17.132" y="-3.308" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.994" y="184.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="345.480" y="-2.327" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="-4.875" y="105.114" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="2.498" y="173.382" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="1" town="Town01">
    <waypoint x="121.625" y="134.526" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="61.625" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="24.628" y="5.005" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="335.371" y="5.004" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="332.125" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="81.244" y="88.375" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="4.875" y="29.303" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="307.951" y="4.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_3" type="S4">
        <trigger_point x="355.125" y="51.203" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="2" town="Town01">
    <waypoint x="29.939" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="238.375" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="359.125" y="164.693" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="51.939" y="91.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="142.939" y="91.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_2" type="S9">
        <trigger_point x="203.939" y="91.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_3" type="Jaywalker">
        <trigger_point x="267.302" y="181.625" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="3" town="Town01">
    <waypoint x="121.625" y="68.588" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="180.000" y="4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="238.375" y="39.903" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="135.350" y="4.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="201.350" y="4.875" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="4" town="Town01">
    <waypoint x="194.745" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="121.625" y="46.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="44.205" y="-1.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="180.745" y="88.375" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="121.625" y="39.063" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="5" town="Town01">
    <waypoint x="308.109" y="184.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="342.869" y="-3.307" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="-4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-4.875" y="27.765" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="346.653" y="181.800" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="361.386" y="12.507" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="217.018" y="-4.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="86.018" y="-4.875" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="6" town="Town01">
    <waypoint x="241.625" y="53.521" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="180.000" y="-1.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="19.605" y="-0.652" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="70.218" y="181.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="195.850" y="-1.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="6.293" y="7.241" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="7" town="Town01">
    <waypoint x="-1.625" y="40.663" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="105.500" y="181.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="-0.007" y="162.481" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="8" town="Town01">
    <waypoint x="241.625" y="68.508" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="180.000" y="-1.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="118.375" y="46.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="118.375" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="181.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="359.016" y="164.932" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="118.375" y="140.836" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="258.509" y="181.625" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="9" town="Town01">
    <waypoint x="297.765" y="184.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="342.869" y="-3.307" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="155.701" y="-4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="340.688" y="183.931" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="364.526" y="22.315" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="305.361" y="-4.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_3" type="S5">
        <trigger_point x="220.361" y="-4.875" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="10" town="Town01">
    <waypoint x="118.375" y="34.058" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="118.375" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="49.297" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="118.375" y="141.058" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="11" town="Town01">
    <waypoint x="260.014" y="181.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="298.375" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="241.625" y="46.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="355.125" y="33.838" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="352.177" y="174.248" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="241.625" y="38.588" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="12" town="Town01">
    <waypoint x="62.848" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="30.494" y="4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="26.848" y="175.123" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="4.875" y="53.595" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="13" town="Town01">
    <waypoint x="175.001" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="121.625" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="121.625" y="46.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="335.371" y="5.004" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="286.739" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="331.867" y="4.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="355.125" y="144.120" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="14" town="Town01">
    <waypoint x="2.174" y="12.756" z="0.0" pitch="0.0" roll="0.0" yaw="119.445" />
    <waypoint x="61.625" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="118.375" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="181.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="361.625" y="104.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="23.764" y="91.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="83.764" y="91.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="161.119" y="181.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_3" type="S5">
        <trigger_point x="314.119" y="181.625" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="15" town="Town01">
    <waypoint x="4.875" y="143.861" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="89.437" y="4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="4.875" y="27.861" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="16" town="Town01">
    <waypoint x="344.263" y="7.960" z="0.0" pitch="0.0" roll="0.0" yaw="30.494" />
    <waypoint x="335.372" y="174.995" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="121.625" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="202.138" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="355.125" y="142.070" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="158.678" y="175.125" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="17" town="Town01">
    <waypoint x="12.971" y="181.619" z="0.0" pitch="0.0" roll="0.0" yaw="25.787" />
    <waypoint x="180.000" y="184.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="342.868" y="183.308" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="364.875" y="71.296" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="35.473" y="184.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="167.473" y="184.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="261.473" y="184.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="325.473" y="184.875" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="18" town="Town01">
    <waypoint x="49.145" y="178.375" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="72.358" y="1.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="7.112" y="168.755" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="1.625" y="51.998" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="19" town="Town01">
    <waypoint x="298.327" y="181.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="298.375" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="238.375" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="340.395" y="180.652" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="305.324" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="275.957" y="88.375" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="276.998" y="181.625" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="20" town="Town01">
    <waypoint x="45.023" y="178.375" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="22.102" y="2.104" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="1.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="328.892" y="1.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="9.024" y="170.906" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="1.625" y="63.877" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="12.259" y="6.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="172.271" y="1.625" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="21" town="Town01">
    <waypoint x="329.101" y="4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="298.375" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="118.375" y="107.648" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="346.166" y="9.222" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_1" type="S7">
        <trigger_point x="275.709" y="88.375" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="22" town="Town01">
    <waypoint x="190.095" y="181.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="241.625" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="121.625" y="46.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="1.629" y="13.753" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="241.625" y="126.233" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="195.954" y="88.375" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="121.625" y="39.264" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="88.590" y="-1.625" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="23" town="Town01">
    <waypoint x="238.375" y="110.759" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="180.000" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="24.629" y="174.996" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.588" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="238.375" y="141.759" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="184.301" y="175.125" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="24" town="Town01">
    <waypoint x="149.046" y="181.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="241.625" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="241.625" y="46.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="-1.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="12.832" y="2.131" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="171.046" y="181.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="186.609" y="-1.625" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="25" town="Town01">
    <waypoint x="167.317" y="-1.625" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="19.605" y="-0.652" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="61.625" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="238.375" y="117.467" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="101.317" y="-1.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="16.399" y="91.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="139.399" y="91.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_3" type="S9">
        <trigger_point x="204.399" y="91.625" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="26" town="Town01">
    <waypoint x="5.618" y="21.326" z="0.0" pitch="0.0" roll="0.0" yaw="-75.147" />
    <waypoint x="180.000" y="4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="238.375" y="46.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="238.375" y="165.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="24.000" y="5.082" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="169.991" y="4.875" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="27" town="Town01">
    <waypoint x="57.447" y="-1.625" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="61.625" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="198.812" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="39.447" y="-1.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="-1.625" y="50.595" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="26.267" y="91.625" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="28" town="Town01">
    <waypoint x="189.355" y="184.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="342.868" y="183.308" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="342.869" y="-3.307" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="-4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="90.696" y="-4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="360.078" y="169.812" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="364.846" y="25.708" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="216.771" y="-4.875" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="29" town="Town01">
    <waypoint x="300.383" y="184.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="288.853" y="-4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="334.383" y="184.843" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="364.875" y="66.680" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="357.370" y="6.460" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="30" town="Town01">
    <waypoint x="241.625" y="147.883" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="241.625" y="46.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="335.371" y="5.004" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="261.057" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="241.625" y="125.883" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="267.055" y="4.875" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="31" town="Town01">
    <waypoint x="304.252" y="178.375" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="180.000" y="178.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="22.103" y="177.896" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="22.102" y="2.104" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="157.201" y="1.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="102.252" y="178.375" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="29.252" y="178.375" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="1.625" y="44.104" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="55.043" y="1.625" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="32" town="Town01">
    <waypoint x="216.366" y="178.375" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="22.103" y="177.896" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.456" y="1.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="98.366" y="178.375" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="20.441" y="177.511" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="1.625" y="30.219" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="33" town="Town01">
    <waypoint x="241.625" y="67.417" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="180.000" y="-1.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="19.605" y="-0.652" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="57.903" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="241.625" y="39.417" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="188.745" y="-1.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="11.604" y="2.871" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="34" town="Town01">
    <waypoint x="355.125" y="151.119" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="180.000" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="24.629" y="174.996" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="61.625" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="121.625" y="60.868" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="348.822" y="168.462" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="56.628" y="175.125" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="35.562" y="91.625" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="35" town="Town01">
    <waypoint x="183.466" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="118.375" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="31.461" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="118.375" y="140.816" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="36" town="Town01">
    <waypoint x="364.875" y="30.792" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="180.000" y="-4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="17.132" y="-3.308" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="73.134" y="184.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="202.855" y="-4.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="46.855" y="-4.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="-4.875" y="108.082" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="37" town="Town01">
    <waypoint x="279.293" y="184.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="262.552" y="-4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="364.516" y="157.752" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="364.875" y="52.770" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="332.833" y="-4.875" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="38" town="Town01">
    <waypoint x="238.375" y="41.553" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="180.000" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="14.500" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="221.756" y="88.375" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="82.756" y="88.375" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="39" town="Town01">
    <waypoint x="358.375" y="35.009" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="337.898" y="177.896" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="178.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="22.103" y="177.896" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="1.625" y="40.459" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="87.845" y="178.375" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="15.304" y="175.515" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
