<routes>
  <route id="0" town="Town05">
    <waypoint x="445.250" y="48.121" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="275.000" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.250" y="-55.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="251.444" y="-103.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="428.510" y="0.002" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="303.487" y="-5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="225.250" y="-40.494" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="1" town="Town05">
    <waypoint x="434.750" y="367.343" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="275.000" y="394.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="394.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="93.981" y="394.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="412.524" y="394.619" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="310.528" y="394.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="2" town="Town05">
    <waypoint x="225.250" y="178.000" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="225.250" y="50.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="434.750" y="85.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="225.250" y="39.000" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="366.980" y="5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="434.051" y="24.163" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="3" town="Town05">
    <waypoint x="221.750" y="273.090" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="221.750" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.250" y="98.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="111.750" y="51.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="40.497" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="221.750" y="178.090" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="146.400" y="98.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="4" town="Town05">
    <waypoint x="77.625" y="194.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="5.250" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="56.750" y="101.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="111.750" y="51.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="172.560" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="5.250" y="182.639" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="73.848" y="101.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="111.750" y="70.959" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="5" town="Town05">
    <waypoint x="294.794" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="165.000" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="51.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="148.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="40.726" y="194.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="108.250" y="18.897" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="108.250" y="160.897" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="6" town="Town05">
    <waypoint x="199.432" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="56.750" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="4.624" y="389.078" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="185.432" y="298.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="39.432" y="298.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="7" town="Town05">
    <waypoint x="331.750" y="61.066" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="275.000" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="218.250" y="50.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="276.750" y="101.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="328.250" y="151.462" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="331.750" y="39.066" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="218.250" y="15.314" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="8" town="Town05">
    <waypoint x="156.763" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="108.250" y="51.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="148.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="76.837" y="194.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="108.250" y="36.928" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="108.250" y="160.928" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="9" town="Town05">
    <waypoint x="331.750" y="175.591" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="383.250" y="101.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="428.651" y="4.308" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="289.074" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="400.394" y="101.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="441.750" y="36.916" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="10" town="Town05">
    <waypoint x="166.955" y="398.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="13.855" y="393.180" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="1.750" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="1.750" y="164.051" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="36.955" y="398.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="1.750" y="276.325" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="11" town="Town05">
    <waypoint x="51.655" y="194.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="5.250" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="56.750" y="101.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="193.559" y="101.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="5.250" y="177.668" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="30.820" y="101.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="129.820" y="101.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
