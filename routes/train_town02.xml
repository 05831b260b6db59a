<routes>
  <route id="0" town="Town02">
    <waypoint x="168.500" y="133.429" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.410" y="6.409" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="50.538" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="120.265" y="168.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="29.511" y="-1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="1" town="Town02">
    <waypoint x="86.500" y="149.837" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.410" y="163.590" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.531" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="135.580" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="35.768" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="4.497" y="13.892" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="2" town="Town02">
    <waypoint x="12.663" y="164.776" z="0.0" pitch="0.0" roll="0.0" yaw="-147.187" />
    <waypoint x="8.531" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.468" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="146.582" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="2.052" y="149.611" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="4.370" y="14.125" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="160.974" y="8.050" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="3" town="Town02">
    <waypoint x="86.500" y="59.631" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="161.468" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="168.495" y="144.904" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="86.500" y="35.631" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="124.752" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="4" town="Town02">
    <waypoint x="128.888" y="168.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.590" y="6.410" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="56.202" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="119.888" y="168.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="108.872" y="86.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="171.500" y="72.758" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="5" town="Town02">
    <waypoint x="153.061" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.468" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="137.289" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="120.061" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="168.492" y="25.010" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="6" town="Town02">
    <waypoint x="1.500" y="40.311" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="168.500" y="52.830" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="1.500" y="27.311" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="109.996" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="7" town="Town02">
    <waypoint x="18.325" y="170.528" z="0.0" pitch="0.0" roll="0.0" yaw="15.168" />
    <waypoint x="163.590" y="163.591" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.410" y="163.590" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="113.150" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="169.015" y="155.808" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="49.167" y="171.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="8" town="Town02">
    <waypoint x="168.500" y="128.932" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="7.471" y="164.595" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="167.641" y="150.856" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="86.500" y="152.377" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="35.008" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="9" town="Town02">
    <waypoint x="86.500" y="132.529" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.531" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="4.377" y="14.111" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="35.161" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="1.500" y="34.777" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="83.500" y="20.906" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="10" town="Town02">
    <waypoint x="1.613" y="23.195" z="0.0" pitch="0.0" roll="0.0" yaw="-84.607" />
    <waypoint x="83.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.531" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="168.500" y="74.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="35.125" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="99.566" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="11" town="Town02">
    <waypoint x="-1.500" y="28.784" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="42.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.532" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="98.852" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="83.500" y="96.538" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="65.085" y="168.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="49.606" y="86.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="12" town="Town02">
    <waypoint x="168.500" y="135.891" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.469" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.532" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="50.608" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="120.802" y="168.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="134.962" y="86.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="168.500" y="121.342" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_3" type="Jaywalker">
        <trigger_point x="41.350" y="168.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="13" town="Town02">
    <waypoint x="-1.500" y="138.982" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="170.007" y="153.347" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="0.511" y="154.721" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="109.575" y="171.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="14" town="Town02">
    <waypoint x="102.874" y="171.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.410" y="6.409" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="34.426" y="171.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="116.874" y="171.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_1" type="S9">
        <trigger_point x="120.164" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="15" town="Town02">
    <waypoint x="43.917" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.410" y="163.590" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.590" y="163.591" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="171.500" y="49.259" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="50.917" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="83.500" y="49.299" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="19.691" y="170.866" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="111.646" y="171.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="16" town="Town02">
    <waypoint x="171.500" y="31.289" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="6.410" y="6.409" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.590" y="163.591" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="152.739" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="169.942" y="16.466" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="19.269" y="86.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="17" town="Town02">
    <waypoint x="83.500" y="114.793" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="163.590" y="163.591" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="155.959" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="83.500" y="134.793" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="134.163" y="171.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="18" town="Town02">
    <waypoint x="83.500" y="21.530" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.531" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.531" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="49.607" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="35.092" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="1.500" y="36.710" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="49.597" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="8.110" y="8.965" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="19" town="Town02">
    <waypoint x="86.500" y="145.059" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.531" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.468" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="96.000" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="35.691" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="1.500" y="53.306" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="20" town="Town02">
    <waypoint x="83.500" y="101.111" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="163.590" y="163.591" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="171.500" y="50.815" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="112.481" y="171.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="171.281" y="147.917" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="21" town="Town02">
    <waypoint x="146.789" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.531" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="48.999" y="168.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="1.500" y="52.405" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="49.902" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="83.500" y="105.284" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="22" town="Town02">
    <waypoint x="21.480" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.469" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.532" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="159.000" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="56.835" y="168.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="1.500" y="120.528" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="23" town="Town02">
    <waypoint x="168.476" y="145.556" z="0.0" pitch="0.0" roll="0.0" yaw="93.014" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.531" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="38.658" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="120.138" y="168.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="6.335" y="11.057" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="83.500" y="15.688" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="24" town="Town02">
    <waypoint x="155.583" y="0.881" z="0.0" pitch="0.0" roll="0.0" yaw="-155.253" />
    <waypoint x="6.410" y="6.409" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.468" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="124.336" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="86.500" y="35.588" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="157.124" y="5.092" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="25" town="Town02">
    <waypoint x="171.469" y="145.726" z="0.0" pitch="0.0" roll="0.0" yaw="-87.533" />
    <waypoint x="127.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="170.236" y="152.656" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="153.356" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="83.500" y="134.014" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="111.381" y="171.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="26" town="Town02">
    <waypoint x="132.665" y="171.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.410" y="6.409" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="115.467" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="143.665" y="171.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="171.500" y="120.741" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="8.898" y="4.210" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_3" type="S9">
        <trigger_point x="49.342" y="86.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="27" town="Town02">
    <waypoint x="1.072" y="14.004" z="0.0" pitch="0.0" roll="0.0" yaw="114.739" />
    <waypoint x="6.410" y="163.590" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.590" y="163.591" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.590" y="6.410" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="30.726" y="-1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="4.362" y="161.295" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="143.219" y="171.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="171.500" y="54.186" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="28" town="Town02">
    <waypoint x="83.500" y="127.682" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="8.532" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="133.081" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="9.460" y="162.351" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_1" type="DoubleGreen">
        <trigger_point x="49.755" y="86.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="29" town="Town02">
    <waypoint x="86.500" y="44.197" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="161.468" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.410" y="6.409" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="56.273" y="171.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="-0.237" y="17.350" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="-1.500" y="142.221" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="30" town="Town02">
    <waypoint x="169.978" y="153.428" z="0.0" pitch="0.0" roll="0.0" yaw="-70.548" />
    <waypoint x="163.590" y="6.410" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="71.327" y="-1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="171.500" y="62.599" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="145.005" y="-1.494" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="31" town="Town02">
    <waypoint x="29.665" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.468" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.468" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="113.175" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="86.500" y="35.965" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="126.413" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="32" town="Town02">
    <waypoint x="38.043" y="-1.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="6.410" y="163.590" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.419" y="163.599" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="21.064" y="-1.131" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_1" type="S8">
        <trigger_point x="86.500" y="120.487" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="33" town="Town02">
    <waypoint x="83.500" y="36.161" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="39.332" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="35.455" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="1.500" y="44.077" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="34" town="Town02">
    <waypoint x="65.685" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="6.410" y="163.590" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="124.266" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="35.685" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="86.500" y="65.349" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="35" town="Town02">
    <waypoint x="86.500" y="130.057" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.410" y="163.590" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="140.242" y="171.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="35.689" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="-1.497" y="144.682" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="36" town="Town02">
    <waypoint x="83.500" y="122.537" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="163.590" y="163.591" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.590" y="6.410" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.410" y="6.409" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="24.585" y="171.483" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="106.905" y="171.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="171.500" y="56.501" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="18.008" y="-0.438" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="-1.500" y="122.685" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="37" town="Town02">
    <waypoint x="4.070" y="155.302" z="0.0" pitch="0.0" roll="0.0" yaw="-117.316" />
    <waypoint x="8.531" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="141.210" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="1.500" y="46.704" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="83.500" y="24.985" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="38" town="Town02">
    <waypoint x="167.257" y="17.882" z="0.0" pitch="0.0" roll="0.0" yaw="71.011" />
    <waypoint x="127.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.468" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="129.926" y="171.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="154.867" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="168.500" y="49.200" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="39" town="Town02">
    <waypoint x="1.500" y="33.373" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="83.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.410" y="163.590" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="0.916" y="155.660" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="18.058" y="2.685" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="83.500" y="49.314" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="-1.262" y="148.058" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_3" type="S4">
        <trigger_point x="49.662" y="171.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
