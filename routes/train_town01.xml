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
        <trigger_point x="-4.875" y="105.273" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="2.601" y="173.503" z="0.0" yaw="0.0" />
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
      <scenario name="S2_0" type="S2">
        <trigger_point x="56.824" y="4.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="355.125" y="51.089" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="2" town="Town01">
    <waypoint x="190.748" y="-1.625" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="118.375" y="46.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="61.625" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="24.628" y="5.005" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="238.375" y="40.422" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="158.748" y="-1.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="54.666" y="4.875" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="3" town="Town01">
    <waypoint x="295.505" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="335.372" y="174.995" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="121.625" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="241.625" y="14.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="313.049" y="175.125" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="158.049" y="175.125" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="4" town="Town01">
    <waypoint x="241.625" y="53.521" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="180.000" y="-1.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="19.605" y="-0.652" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="70.218" y="181.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="6.238" y="7.305" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="-1.625" y="127.276" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="5" town="Town01">
    <waypoint x="-1.625" y="40.663" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="105.500" y="181.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="-0.007" y="162.481" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="6" town="Town01">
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
        <trigger_point x="258.508" y="181.625" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="7" town="Town01">
    <waypoint x="297.765" y="184.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="342.869" y="-3.307" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="155.701" y="-4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="340.688" y="183.931" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="304.549" y="-4.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="220.549" y="-4.875" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="8" town="Town01">
    <waypoint x="304.387" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="241.625" y="46.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="335.371" y="5.004" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="335.372" y="174.995" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="241.625" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="273.867" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="353.863" y="19.646" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="278.964" y="175.125" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="9" town="Town01">
    <waypoint x="241.625" y="156.157" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="241.625" y="46.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="335.371" y="5.004" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="335.372" y="174.995" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="69.512" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="241.625" y="126.157" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="345.910" y="9.036" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="10" town="Town01">
    <waypoint x="143.403" y="4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="238.375" y="46.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="118.375" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="4.875" y="119.266" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="201.403" y="4.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="96.749" y="175.125" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="11" town="Town01">
    <waypoint x="118.375" y="39.515" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="61.625" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="93.426" y="4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="37.794" y="88.375" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="4.875" y="52.854" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="28.400" y="4.875" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="12" town="Town01">
    <waypoint x="189.293" y="178.375" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="22.103" y="177.896" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="22.102" y="2.104" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="206.626" y="1.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="16.579" y="176.128" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="31.705" y="1.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="141.705" y="1.625" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="13" town="Town01">
    <waypoint x="355.125" y="144.274" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="241.625" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="175.643" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="352.778" y="162.909" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="279.472" y="175.125" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_2" type="DoubleGreen">
        <trigger_point x="241.625" y="124.540" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="14" town="Town01">
    <waypoint x="166.836" y="-1.625" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="118.375" y="46.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="118.375" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="24.629" y="174.996" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="22.713" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="4.875" y="127.965" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="15" town="Town01">
    <waypoint x="154.175" y="181.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="241.625" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="118.375" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="24.629" y="174.996" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="57.215" y="4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="201.175" y="181.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="4.875" y="42.385" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="16" town="Town01">
    <waypoint x="45.023" y="178.375" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="22.102" y="2.104" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="1.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="328.892" y="1.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="9.024" y="170.906" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="49.857" y="1.625" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="17" town="Town01">
    <waypoint x="1.625" y="43.590" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="180.000" y="1.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="337.897" y="2.104" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="358.375" y="106.903" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="2.010" y="22.612" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="351.408" y="9.541" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="18" town="Town01">
    <waypoint x="358.375" y="38.512" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="337.898" y="177.896" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.447" y="178.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="325.072" y="178.375" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="221.072" y="178.375" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="19" town="Town01">
    <waypoint x="346.133" y="170.802" z="0.0" pitch="0.0" roll="0.0" yaw="143.770" />
    <waypoint x="180.000" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="121.625" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="121.625" y="46.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.500" y="4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="327.059" y="175.125" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="121.625" y="39.125" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="159.814" y="4.875" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="20" town="Town01">
    <waypoint x="11.258" y="180.714" z="0.0" pitch="0.0" roll="0.0" yaw="29.265" />
    <waypoint x="180.000" y="184.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="364.875" y="104.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="31.537" y="184.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="257.537" y="184.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="355.889" y="175.175" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="21" town="Town01">
    <waypoint x="364.875" y="142.990" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="342.869" y="-3.307" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="146.279" y="-4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="313.111" y="-4.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="220.111" y="-4.875" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="22" town="Town01">
    <waypoint x="295.839" y="181.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="298.375" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="238.375" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="93.922" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="359.490" y="163.841" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="23" town="Town01">
    <waypoint x="185.774" y="1.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="337.897" y="2.104" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="337.898" y="177.896" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="178.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="10.449" y="172.231" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="358.185" y="23.964" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="328.190" y="178.375" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="24" town="Town01">
    <waypoint x="49.662" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="298.375" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="319.394" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="204.662" y="91.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="320.662" y="91.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="355.125" y="141.597" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="25" town="Town01">
    <waypoint x="183.840" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="121.625" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="121.625" y="46.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="355.125" y="53.409" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="266.039" y="4.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="332.039" y="4.875" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="26" town="Town01">
    <waypoint x="298.989" y="178.375" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="180.000" y="178.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.755" y="168.295" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="65.989" y="178.375" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="27" town="Town01">
    <waypoint x="118.375" y="36.974" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="118.375" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="181.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="340.395" y="180.652" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="298.375" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="241.625" y="54.177" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="118.375" y="141.974" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="361.439" y="156.198" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="28" town="Town01">
    <waypoint x="281.221" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="335.372" y="174.995" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="64.827" y="175.125" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="292.221" y="91.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="306.500" y="175.125" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="29" town="Town01">
    <waypoint x="118.375" y="44.395" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="118.375" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="24.629" y="174.996" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="61.625" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="121.625" y="66.679" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="5.140" y="156.392" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="85.530" y="91.625" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="30" town="Town01">
    <waypoint x="268.265" y="184.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="342.869" y="-3.307" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="-4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="74.113" y="-4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="278.265" y="184.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="355.702" y="175.371" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="333.839" y="-4.858" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="31" town="Town01">
    <waypoint x="-3.971" y="160.528" z="0.0" pitch="0.0" roll="0.0" yaw="76.008" />
    <waypoint x="180.000" y="184.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="342.868" y="183.308" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="254.500" y="-4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="54.536" y="184.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="362.507" y="165.045" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="364.875" y="53.352" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="32" town="Town01">
    <waypoint x="73.817" y="178.375" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="1.625" y="29.428" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="62.817" y="178.375" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="3.448" y="162.437" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="33" town="Town01">
    <waypoint x="364.875" y="137.928" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="342.869" y="-3.307" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="181.805" y="-4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="305.024" y="-4.875" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="34" town="Town01">
    <waypoint x="149.405" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="241.625" y="46.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="335.371" y="5.004" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="337.581" y="174.643" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="204.405" y="91.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="336.616" y="5.175" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="355.125" y="107.885" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="35" town="Town01">
    <waypoint x="13.737" y="181.983" z="0.0" pitch="0.0" roll="0.0" yaw="24.918" />
    <waypoint x="180.000" y="184.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="320.283" y="184.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="56.322" y="184.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="258.322" y="184.875" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="36" town="Town01">
    <waypoint x="121.625" y="73.265" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="19.605" y="-0.652" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="61.625" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="212.061" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="-1.625" y="51.561" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="147.233" y="91.625" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="37" town="Town01">
    <waypoint x="118.375" y="29.638" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="180.000" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="241.625" y="46.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="355.125" y="59.399" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="241.625" y="38.801" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="272.135" y="4.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="338.089" y="5.473" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="38" town="Town01">
    <waypoint x="37.681" y="91.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="118.375" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="181.625" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="241.625" y="133.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="220.769" y="88.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="48.681" y="91.625" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="118.375" y="142.368" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_2" type="DoubleGreen">
        <trigger_point x="241.625" y="125.288" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="39" town="Town01">
    <waypoint x="277.986" y="184.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="342.869" y="-3.307" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="180.000" y="-4.875" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="10.169" y="-0.065" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="310.986" y="184.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="315.237" y="-4.875" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="73.237" y="-4.875" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
