<routes>
  <route id="0" town="Town02">
    <waypoint x="139.655" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="218.504" y="54.999" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="194.000" y="108.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="149.392" y="105.145" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.382" y="91.618" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="119.854" y="75.608" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="116.500" y="33.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="13.240" y="4.721" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="223.943" y="75.631" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="73.373" y="-1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="1" town="Town02">
    <waypoint x="294.749" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="332.437" y="210.968" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="218.364" y="218.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="309.749" y="111.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="343.500" y="141.134" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="334.695" y="208.841" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="2" town="Town02">
    <waypoint x="343.500" y="170.890" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="241.496" y="165.001" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="301.261" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="342.515" y="194.809" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="265.584" y="218.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_2" type="S9">
        <trigger_point x="236.148" y="144.593" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="3" town="Town02">
    <waypoint x="52.323" y="108.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="12.563" y="9.032" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="113.500" y="33.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="110.145" y="75.608" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="96.618" y="91.618" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="80.608" y="105.146" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="36.000" y="108.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="1.500" y="61.402" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="1.500" y="97.939" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="79.586" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="4" town="Town02">
    <waypoint x="332.379" y="211.017" z="0.0" pitch="0.0" roll="0.0" yaw="139.549" />
    <waypoint x="241.496" y="165.001" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="194.000" y="108.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="149.392" y="105.145" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.382" y="91.618" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="119.854" y="75.608" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="116.500" y="33.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="172.500" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="342.897" y="26.876" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="236.365" y="145.126" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="257.808" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="5" town="Town02">
    <waypoint x="200.497" y="108.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="149.392" y="105.145" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.382" y="91.618" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="115.000" y="84.005" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="96.618" y="91.618" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="89.005" y="110.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="96.618" y="128.382" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="110.146" y="144.392" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="113.500" y="186.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="172.500" y="221.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="346.444" y="188.916" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="113.500" y="184.939" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="241.308" y="221.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="6" town="Town02">
    <waypoint x="113.500" y="172.003" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="1.500" y="155.173" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="113.500" y="184.003" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="56.620" y="218.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="7" town="Town02">
    <waypoint x="-1.500" y="50.881" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="36.000" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="80.608" y="114.855" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="96.618" y="128.382" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="115.000" y="135.995" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.382" y="128.382" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="140.995" y="110.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.382" y="91.618" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="115.000" y="84.005" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="96.618" y="91.618" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="89.005" y="110.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="96.618" y="128.382" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="115.000" y="135.995" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.382" y="128.382" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="140.995" y="110.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.382" y="91.618" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="115.000" y="84.005" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="93.467" y="95.566" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="-1.500" y="75.881" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="40.251" y="111.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="109.385" y="135.381" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="8" town="Town02">
    <waypoint x="289.760" y="221.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="287.500" y="108.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="194.000" y="108.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="142.028" y="101.012" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="306.760" y="221.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="346.500" y="145.427" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_2" type="S7">
        <trigger_point x="265.059" y="108.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="9" town="Town02">
    <waypoint x="116.500" y="48.707" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="172.500" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="343.500" y="71.373" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="116.500" y="35.707" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="145.677" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="301.677" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="10" town="Town02">
    <waypoint x="156.749" y="221.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="241.496" y="165.001" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="287.500" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="332.437" y="210.968" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="241.496" y="165.001" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="279.043" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="232.985" y="194.029" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="309.392" y="111.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="340.095" y="201.239" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_3" type="S4">
        <trigger_point x="265.700" y="218.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="11" town="Town02">
    <waypoint x="41.717" y="108.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="10.436" y="213.096" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="172.500" y="221.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="240.246" y="174.057" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="-1.500" y="122.654" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="48.467" y="221.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="126.467" y="221.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="12" town="Town02">
    <waypoint x="173.835" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="332.436" y="9.032" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="332.437" y="210.968" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="241.496" y="165.001" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="194.000" y="108.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="142.028" y="101.012" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="330.550" y="7.544" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="343.500" y="136.360" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_2" type="DoubleGreen">
        <trigger_point x="236.348" y="145.083" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="202.466" y="108.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="13" town="Town02">
    <waypoint x="116.500" y="203.929" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="119.855" y="144.392" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.382" y="128.382" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="149.392" y="114.854" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="194.000" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="287.500" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="311.106" y="-1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="116.500" y="193.929" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_1" type="DoubleGreen">
        <trigger_point x="194.013" y="111.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="346.500" y="61.620" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="14" town="Town02">
    <waypoint x="341.502" y="15.119" z="0.0" pitch="0.0" roll="0.0" yaw="-121.148" />
    <waypoint x="172.500" y="-1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="113.500" y="33.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="110.145" y="75.608" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="96.618" y="91.618" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="89.005" y="110.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="96.618" y="128.382" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="115.000" y="135.995" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.382" y="128.382" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="149.392" y="114.854" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="172.906" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="150.390" y="-1.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="121.260" y="135.222" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="15" town="Town02">
    <waypoint x="55.182" y="218.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="36.000" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="80.608" y="114.855" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="96.618" y="128.382" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="110.146" y="144.392" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="113.500" y="186.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="12.564" y="210.968" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="36.000" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="80.608" y="114.855" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="96.618" y="128.382" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="122.217" y="134.899" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="14.464" y="212.466" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="1.500" y="145.657" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="20.954" y="111.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="16" town="Town02">
    <waypoint x="167.943" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="343.500" y="79.192" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="263.943" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="327.272" y="5.452" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="17" town="Town02">
    <waypoint x="323.622" y="108.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="221.504" y="55.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="172.500" y="-1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="10.437" y="6.904" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="36.000" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="80.608" y="114.855" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="100.566" y="131.533" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="308.622" y="108.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="190.974" y="-1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="18" town="Town02">
    <waypoint x="213.460" y="-1.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="113.500" y="33.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="110.145" y="75.608" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="96.618" y="91.618" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="80.608" y="105.146" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="36.000" y="108.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="54.310" y="221.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="150.460" y="-1.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="113.500" y="34.908" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="-1.500" y="165.221" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="19" town="Town02">
    <waypoint x="228.114" y="21.201" z="0.0" pitch="0.0" roll="0.0" yaw="99.111" />
    <waypoint x="238.496" y="164.999" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="168.395" y="218.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="220.661" y="42.914" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="233.189" y="184.720" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="20" town="Town02">
    <waypoint x="113.500" y="172.845" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="172.500" y="221.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="241.496" y="165.001" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="221.504" y="55.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="172.500" y="-1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="113.500" y="33.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="106.012" y="82.972" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="127.215" y="221.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="194.215" y="221.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="21" town="Town02">
    <waypoint x="179.967" y="218.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="116.500" y="186.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="119.855" y="144.392" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.382" y="128.382" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="140.995" y="110.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.382" y="91.618" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="119.854" y="75.608" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="116.500" y="33.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="140.803" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="116.500" y="166.589" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="116.500" y="35.400" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="22" town="Town02">
    <waypoint x="233.854" y="146.913" z="0.0" pitch="0.0" roll="0.0" yaw="67.842" />
    <waypoint x="172.500" y="218.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="12.564" y="210.968" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="46.651" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="210.969" y="218.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="1.500" y="145.445" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="23" town="Town02">
    <waypoint x="7.720" y="210.475" z="0.0" pitch="0.0" roll="0.0" yaw="47.251" />
    <waypoint x="172.500" y="221.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="237.256" y="147.322" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="21.834" y="219.641" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="194.630" y="221.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="24" town="Town02">
    <waypoint x="70.327" y="221.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="116.500" y="186.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="119.855" y="144.392" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.382" y="128.382" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="140.995" y="110.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.382" y="91.618" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="115.000" y="84.005" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="96.618" y="91.618" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="80.608" y="105.146" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="36.000" y="108.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="91.967" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="97.586" y="90.700" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="35.863" y="108.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="25" town="Town02">
    <waypoint x="241.493" y="165.534" z="0.0" pitch="0.0" roll="0.0" yaw="-89.696" />
    <waypoint x="287.500" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="342.340" y="195.461" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="236.065" y="144.388" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="268.294" y="111.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="343.500" y="130.679" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="26" town="Town02">
    <waypoint x="272.786" y="221.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="334.564" y="6.904" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="220.892" y="67.771" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="284.786" y="221.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="346.500" y="42.401" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="265.588" y="-1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="27" town="Town02">
    <waypoint x="285.764" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="332.437" y="210.968" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="172.500" y="218.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="116.500" y="186.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="119.855" y="144.392" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.382" y="128.382" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="149.392" y="114.854" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="194.000" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="230.585" y="24.189" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="343.500" y="147.149" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="297.326" y="218.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="150.326" y="218.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="28" town="Town02">
    <waypoint x="265.075" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="332.437" y="210.968" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="172.500" y="218.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="53.028" y="218.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="309.075" y="111.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="343.500" y="157.456" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="327.338" y="214.511" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="189.020" y="218.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="29" town="Town02">
    <waypoint x="148.678" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="218.504" y="54.999" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="238.496" y="164.999" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="334.563" y="213.096" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="312.197" y="-1.498" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="160.678" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_1" type="S7">
        <trigger_point x="223.951" y="75.652" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="280.222" y="221.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_3" type="S5">
        <trigger_point x="346.500" y="72.965" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="30" town="Town02">
    <waypoint x="299.154" y="-1.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="172.500" y="-1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="10.437" y="6.904" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="34.290" y="221.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="97.154" y="-1.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="26.199" y="-0.821" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="-1.500" y="45.659" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_3" type="Jaywalker">
        <trigger_point x="-1.500" y="150.659" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="31" town="Town02">
    <waypoint x="233.169" y="145.231" z="0.0" pitch="0.0" roll="0.0" yaw="67.923" />
    <waypoint x="172.500" y="218.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="12.564" y="210.968" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="12.563" y="9.032" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="187.702" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="200.786" y="218.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="46.786" y="218.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="32" town="Town02">
    <waypoint x="238.494" y="165.497" z="0.0" pitch="0.0" roll="0.0" yaw="91.732" />
    <waypoint x="334.563" y="213.096" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="346.500" y="86.727" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="232.839" y="185.584" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="267.313" y="221.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="335.102" y="212.620" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="33" town="Town02">
    <waypoint x="328.314" y="2.603" z="0.0" pitch="0.0" roll="0.0" yaw="-151.847" />
    <waypoint x="172.500" y="-1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="113.500" y="33.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="110.145" y="75.608" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="96.618" y="91.618" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="87.707" y="101.165" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="184.993" y="-1.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="113.500" y="16.374" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="34" town="Town02">
    <waypoint x="231.733" y="199.874" z="0.0" pitch="0.0" roll="0.0" yaw="-82.848" />
    <waypoint x="194.000" y="108.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="149.392" y="105.145" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.382" y="91.618" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="119.854" y="75.608" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="116.500" y="33.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="172.500" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="332.436" y="9.032" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="283.769" y="108.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="116.500" y="35.660" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="148.724" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="299.724" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="35" town="Town02">
    <waypoint x="303.270" y="221.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="287.500" y="108.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="221.504" y="55.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="343.500" y="61.397" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="346.500" y="145.917" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="305.548" y="108.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="227.080" y="34.617" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="263.112" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="36" town="Town02">
    <waypoint x="138.079" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="218.504" y="54.999" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="238.496" y="164.999" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="172.500" y="218.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="116.500" y="186.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="119.855" y="144.392" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.382" y="128.382" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="149.392" y="114.854" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="194.000" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="228.086" y="32.072" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="223.725" y="75.095" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="184.364" y="218.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="116.500" y="182.982" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="37" town="Town02">
    <waypoint x="113.500" y="175.635" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="12.564" y="210.968" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="92.061" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="113.500" y="184.635" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="42.982" y="218.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="1.500" y="186.458" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="1.500" y="85.458" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="38" town="Town02">
    <waypoint x="178.880" y="-1.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="113.500" y="33.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="110.145" y="75.608" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="96.618" y="91.618" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="89.005" y="110.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="96.618" y="128.382" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="110.146" y="144.392" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="113.500" y="209.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="150.880" y="-1.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="113.500" y="51.489" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="89.007" y="109.582" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="39" town="Town02">
    <waypoint x="-1.454" y="188.734" z="0.0" pitch="0.0" roll="0.0" yaw="87.106" />
    <waypoint x="116.500" y="186.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="119.855" y="144.392" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.382" y="128.382" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="149.392" y="114.854" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="194.000" y="111.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="238.496" y="164.999" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="172.500" y="218.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="37.427" y="218.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="79.548" y="221.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="204.480" y="218.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
