<routes>
  <route id="0" town="Town05">
    <waypoint x="331.750" y="143.803" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="276.750" y="98.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="218.250" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="385.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="471.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="530.797" y="224.971" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="487.572" y="503.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.250" y="455.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.250" y="350.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="276.750" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="331.750" y="251.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="198.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="198.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="240.528" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="331.750" y="135.803" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="528.850" y="338.311" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="484.210" y="503.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_3" type="S5">
        <trigger_point x="293.210" y="503.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_4" type="S7">
        <trigger_point x="259.356" y="198.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_5" type="S8">
        <trigger_point x="149.356" y="198.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="1" town="Town05">
    <waypoint x="111.750" y="59.103" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="165.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="423.632" y="9.344" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="383.250" y="98.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="328.250" y="148.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="194.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.250" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.250" y="50.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.250" y="-55.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="487.572" y="-103.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="530.797" y="175.029" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="471.000" y="198.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="394.392" y="198.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="180.383" y="5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_1" type="S9">
        <trigger_point x="258.577" y="194.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_2" type="S9">
        <trigger_point x="225.250" y="-72.406" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_3" type="Jaywalker">
        <trigger_point x="498.853" y="-102.507" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_4" type="S2">
        <trigger_point x="543.250" y="-32.747" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_5" type="S3">
        <trigger_point x="543.250" y="44.253" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_6" type="S7">
        <trigger_point x="479.631" y="198.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="2" town="Town05">
    <waypoint x="379.919" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="441.750" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="428.651" y="4.308" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="218.250" y="50.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="218.250" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="385.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="471.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="530.797" y="224.971" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="365.502" y="503.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="400.919" y="201.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="424.350" y="1.683" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_2" type="S8">
        <trigger_point x="258.891" y="-1.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_3" type="S8">
        <trigger_point x="218.250" y="160.800" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_4" type="S3">
        <trigger_point x="521.611" y="218.806" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_5" type="S5">
        <trigger_point x="543.250" y="286.825" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_6" type="S6">
        <trigger_point x="543.250" y="382.825" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_7" type="S5">
        <trigger_point x="543.111" y="453.822" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_8" type="S5">
        <trigger_point x="429.817" y="503.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="3" town="Town05">
    <waypoint x="443.658" y="19.536" z="0.0" pitch="0.0" roll="0.0" yaw="-107.482" />
    <waypoint x="275.000" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.850" y="1.802" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-5.250" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-5.250" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.849" y="398.197" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="405.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="405.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="431.150" y="398.198" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="445.250" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="471.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="530.797" y="224.971" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="543.250" y="388.745" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="434.250" y="4.419" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="-5.235" y="29.179" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_2" type="S7">
        <trigger_point x="-5.250" y="161.179" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_3" type="S3">
        <trigger_point x="39.278" y="405.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_4" type="S6">
        <trigger_point x="525.151" y="221.238" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="4" town="Town05">
    <waypoint x="214.750" y="427.763" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="-47.572" y="503.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-90.797" y="224.971" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-31.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="55.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="221.750" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.250" y="98.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="111.750" y="51.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="328.250" y="28.461" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="-97.759" y="473.546" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="-103.250" y="295.390" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="-63.077" y="206.731" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_3" type="S8">
        <trigger_point x="221.750" y="138.697" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_4" type="S4">
        <trigger_point x="146.006" y="98.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_5" type="S7">
        <trigger_point x="181.463" y="5.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="5" town="Town05">
    <waypoint x="225.250" y="346.637" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="225.250" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.250" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="276.750" y="101.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="383.250" y="101.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="428.651" y="4.308" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="11.350" y="4.307" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-1.750" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-1.750" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="11.349" y="395.692" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.146" y="401.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="293.850" y="101.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="400.850" y="101.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="401.119" y="-1.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="1.689" y="15.634" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_4" type="S5">
        <trigger_point x="21.567" y="400.605" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="6" town="Town05">
    <waypoint x="331.750" y="155.660" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="276.750" y="98.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.250" y="98.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="148.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="55.000" y="194.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="5.250" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="16.367" y="9.345" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="51.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.250" y="101.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="214.750" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="194.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="55.000" y="194.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="5.250" y="160.299" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="71.428" y="5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_1" type="S9">
        <trigger_point x="181.103" y="101.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_2" type="S7">
        <trigger_point x="149.426" y="194.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="7" town="Town05">
    <waypoint x="111.750" y="171.661" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="111.750" y="51.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="328.250" y="51.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="328.250" y="148.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="328.250" y="251.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="276.750" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.250" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="401.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="221.750" y="350.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="221.750" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="162.464" y="198.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="111.750" y="39.661" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_1" type="S8">
        <trigger_point x="145.704" y="298.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_2" type="S7">
        <trigger_point x="221.750" y="339.130" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="8" town="Town05">
    <waypoint x="111.750" y="272.157" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="165.000" y="205.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="214.750" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.250" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="16.368" y="390.656" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="5.250" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="55.000" y="205.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="251.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.250" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="276.750" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="383.250" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="441.750" y="244.870" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="180.330" y="205.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="108.250" y="360.996" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="9.415" y="383.736" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_3" type="S4">
        <trigger_point x="401.096" y="301.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="9" town="Town05">
    <waypoint x="111.750" y="274.047" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="111.750" y="148.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="56.750" y="98.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="16.367" y="9.345" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="51.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="56.750" y="98.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="16.367" y="9.345" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="281.550" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="111.750" y="239.047" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="70.773" y="5.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
