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
        <trigger_point x="438.872" y="383.205" z="0.0" yaw="0.0" />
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
      <scenario name="S3_1" type="S3">
        <trigger_point x="348.675" y="205.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="3" town="Town05">
    <waypoint x="108.250" y="354.133" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="16.368" y="390.656" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="5.250" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="55.000" y="205.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="166.237" y="205.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="91.380" y="394.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="26.393" y="394.484" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="30.736" y="205.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="4" town="Town05">
    <waypoint x="328.250" y="42.703" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="328.250" y="148.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="328.250" y="251.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="307.234" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="328.250" y="63.703" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="328.250" y="238.703" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="5" town="Town05">
    <waypoint x="22.591" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="111.750" y="148.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="56.750" y="98.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="10.025" y="15.390" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="70.591" y="201.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="111.750" y="174.719" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="85.527" y="98.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="6" town="Town05">
    <waypoint x="108.250" y="322.584" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="16.368" y="390.656" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="29.369" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="54.932" y="394.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="5.250" y="339.804" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="7" town="Town05">
    <waypoint x="225.250" y="57.181" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="225.250" y="-55.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="415.244" y="-103.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="225.250" y="39.181" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="238.306" y="-103.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="301.306" y="-103.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="8" town="Town05">
    <waypoint x="70.865" y="394.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="56.750" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.250" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="214.750" y="338.661" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="6.164" y="376.654" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_1" type="S7">
        <trigger_point x="73.752" y="301.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="145.752" y="301.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="9" town="Town05">
    <waypoint x="37.664" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="5.250" y="345.908" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="73.664" y="301.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="35.863" y="394.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="10" town="Town05">
    <waypoint x="191.413" y="398.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="13.855" y="393.180" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="1.750" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-31.000" y="198.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-72.780" y="186.382" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="9.743" y="389.688" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_1" type="S8">
        <trigger_point x="1.750" y="239.783" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="11" town="Town05">
    <waypoint x="157.357" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="56.750" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="11.349" y="395.692" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="154.502" y="401.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="65.357" y="298.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="-1.750" y="315.333" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="15.968" y="398.479" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="12" town="Town05">
    <waypoint x="428.857" y="13.971" z="0.0" pitch="0.0" roll="0.0" yaw="49.205" />
    <waypoint x="434.750" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="385.000" y="194.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="235.000" y="194.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="434.352" y="25.589" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_1" type="S7">
        <trigger_point x="369.451" y="194.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="294.451" y="194.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="13" town="Town05">
    <waypoint x="328.250" y="37.493" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="328.250" y="148.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="385.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="441.750" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="441.750" y="75.105" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="328.250" y="160.493" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="359.181" y="201.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="14" town="Town05">
    <waypoint x="192.887" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="108.250" y="51.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.250" y="101.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="214.750" y="132.153" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="108.250" y="22.803" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_1" type="S9">
        <trigger_point x="180.996" y="101.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="15" town="Town05">
    <waypoint x="136.999" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="328.250" y="42.659" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="154.999" y="5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="290.999" y="5.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="16" town="Town05">
    <waypoint x="214.750" y="54.208" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="163.250" y="98.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="56.750" y="98.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-1.750" y="185.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="198.304" y="98.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="39.304" y="98.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="17" town="Town05">
    <waypoint x="221.750" y="154.980" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="221.750" y="50.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="51.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.671" y="101.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="221.750" y="64.980" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="149.292" y="-1.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="18" town="Town05">
    <waypoint x="328.250" y="29.461" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="383.250" y="101.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="434.750" y="133.909" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="328.250" y="64.461" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="372.651" y="101.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="19" town="Town05">
    <waypoint x="409.505" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="276.750" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="218.250" y="363.848" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="392.505" y="298.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="294.505" y="298.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="20" town="Town05">
    <waypoint x="221.750" y="167.079" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="221.750" y="50.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="221.750" y="-55.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="193.279" y="-113.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="221.750" y="139.079" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="221.750" y="-39.921" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="21" town="Town05">
    <waypoint x="366.485" y="205.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="434.750" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="434.750" y="367.496" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="434.750" y="226.466" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="22" town="Town05">
    <waypoint x="221.750" y="165.841" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="221.750" y="50.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="221.750" y="-55.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="11.629" y="-113.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="221.750" y="39.841" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="195.293" y="-113.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="114.293" y="-113.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="23" town="Town05">
    <waypoint x="218.250" y="140.175" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="218.250" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="218.250" y="352.334" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="218.250" y="160.175" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="218.250" y="224.175" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="24" town="Town05">
    <waypoint x="282.114" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="385.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="471.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="530.797" y="224.971" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="542.005" y="461.447" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="290.114" y="201.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="370.114" y="201.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="538.883" y="246.882" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="25" town="Town05">
    <waypoint x="271.090" y="205.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="385.000" y="205.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="434.750" y="220.389" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="400.090" y="205.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="26" town="Town05">
    <waypoint x="221.750" y="45.673" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="221.750" y="-55.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-84.452" y="-103.043" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="221.750" y="39.673" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="80.124" y="-113.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="27" town="Town05">
    <waypoint x="225.250" y="374.653" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="276.750" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="331.750" y="251.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="198.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="218.250" y="275.210" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="251.834" y="301.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="331.750" y="278.974" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_2" type="DoubleGreen">
        <trigger_point x="259.285" y="198.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="28" town="Town05">
    <waypoint x="178.482" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="56.750" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="5.250" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="19.021" y="205.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="39.482" y="298.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="5.250" y="264.001" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="29" town="Town05">
    <waypoint x="-5.250" y="44.102" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="-5.250" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-31.000" y="198.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-90.797" y="175.029" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-103.250" y="98.313" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="-5.250" y="122.102" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="-63.231" y="193.141" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="30" town="Town05">
    <waypoint x="441.750" y="156.695" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="428.651" y="4.308" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="328.250" y="77.414" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="441.750" y="41.695" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="369.562" y="-1.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="31" town="Town05">
    <waypoint x="278.097" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="218.250" y="50.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="218.250" y="173.346" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="218.250" y="60.593" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
