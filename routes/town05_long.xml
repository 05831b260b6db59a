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
        <trigger_point x="543.250" y="350.053" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="497.564" y="502.709" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_3" type="S5">
        <trigger_point x="304.589" y="503.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_4" type="S7">
        <trigger_point x="259.737" y="198.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_5" type="S8">
        <trigger_point x="149.737" y="198.250" z="0.0" yaw="0.0" />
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
      <scenario name="S3_1" type="S3">
        <trigger_point x="248.383" y="5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_2" type="S9">
        <trigger_point x="259.331" y="194.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_3" type="S9">
        <trigger_point x="225.250" y="-71.655" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_4" type="Jaywalker">
        <trigger_point x="369.140" y="-103.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_5" type="Jaywalker">
        <trigger_point x="467.140" y="-103.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_6" type="Jaywalker">
        <trigger_point x="543.250" y="17.498" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_7" type="S7">
        <trigger_point x="479.220" y="198.250" z="0.0" yaw="0.0" />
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
      <scenario name="S6_1" type="S6">
        <trigger_point x="441.750" y="166.391" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="441.750" y="62.391" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_3" type="S8">
        <trigger_point x="259.259" y="-1.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_4" type="S8">
        <trigger_point x="218.250" y="160.432" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_5" type="S3">
        <trigger_point x="521.098" y="218.825" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_6" type="S5">
        <trigger_point x="543.250" y="286.405" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_7" type="S6">
        <trigger_point x="543.250" y="381.405" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_8" type="S5">
        <trigger_point x="543.140" y="453.403" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="3" town="Town05">
    <waypoint x="319.553" y="-103.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="530.797" y="175.029" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="471.000" y="198.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="438.250" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="426.146" y="393.179" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="398.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="398.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="13.855" y="393.180" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="1.750" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="1.750" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="13.854" y="6.821" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="236.291" y="1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="420.553" y="-103.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="538.896" y="156.427" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="438.250" y="340.884" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="297.486" y="398.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_4" type="S2">
        <trigger_point x="94.486" y="398.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_5" type="S7">
        <trigger_point x="1.750" y="239.857" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_6" type="S2">
        <trigger_point x="2.418" y="23.905" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="4" town="Town05">
    <waypoint x="152.199" y="405.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="405.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="431.150" y="398.198" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="445.250" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="471.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="530.797" y="224.971" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="487.572" y="503.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.250" y="455.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="405.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="431.150" y="398.198" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="445.250" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="445.250" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="445.250" y="34.514" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="260.199" y="405.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="435.286" y="394.556" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="469.038" y="503.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_3" type="S3">
        <trigger_point x="393.038" y="503.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_4" type="S9">
        <trigger_point x="258.038" y="503.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_5" type="Jaywalker">
        <trigger_point x="444.358" y="377.869" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_6" type="DoubleGreen">
        <trigger_point x="445.250" y="239.935" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="5" town="Town05">
    <waypoint x="415.380" y="98.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="331.750" y="51.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="11.350" y="4.307" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="56.750" y="101.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="148.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="251.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.250" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="221.750" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="221.750" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="221.750" y="50.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="221.750" y="-55.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-113.250" y="10.037" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="331.750" y="82.394" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="313.704" y="-1.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="-1.750" y="60.429" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_3" type="DoubleGreen">
        <trigger_point x="108.250" y="160.103" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_4" type="DoubleGreen">
        <trigger_point x="180.294" y="301.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_5" type="S5">
        <trigger_point x="-7.532" y="-113.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="6" town="Town05">
    <waypoint x="171.551" y="194.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="55.000" y="194.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="5.250" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="16.367" y="9.345" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="214.750" y="50.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="214.750" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="214.750" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="214.750" y="350.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="394.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="111.750" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="56.750" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="5.250" y="260.032" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="5.250" y="168.568" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="5.250" y="46.568" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_2" type="S7">
        <trigger_point x="214.750" y="160.543" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_3" type="DoubleGreen">
        <trigger_point x="214.750" y="260.543" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_4" type="S6">
        <trigger_point x="186.476" y="394.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_5" type="DoubleGreen">
        <trigger_point x="111.750" y="335.995" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="7" town="Town05">
    <waypoint x="183.661" y="98.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="111.750" y="51.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="328.250" y="51.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="383.250" y="101.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="434.750" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="434.750" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="423.633" y="390.655" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="331.750" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="309.249" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="111.750" y="86.674" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="136.814" y="5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_2" type="S8">
        <trigger_point x="328.250" y="64.302" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_3" type="S4">
        <trigger_point x="400.494" y="101.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_4" type="S7">
        <trigger_point x="434.750" y="160.978" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_5" type="S3">
        <trigger_point x="434.750" y="235.978" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_6" type="S3">
        <trigger_point x="434.667" y="371.976" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_7" type="S4">
        <trigger_point x="331.750" y="336.412" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="8" town="Town05">
    <waypoint x="413.845" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="276.750" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.250" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.250" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="401.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="221.750" y="350.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.250" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="56.750" y="298.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="11.349" y="395.692" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="111.750" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.250" y="301.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="214.750" y="350.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="214.750" y="455.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-103.250" y="318.878" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="180.038" y="401.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_1" type="S8">
        <trigger_point x="221.750" y="339.273" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_2" type="DoubleGreen">
        <trigger_point x="145.582" y="298.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_3" type="S4">
        <trigger_point x="70.240" y="401.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_4" type="S3">
        <trigger_point x="142.916" y="301.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_5" type="S2">
        <trigger_point x="163.110" y="503.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_6" type="S3">
        <trigger_point x="-89.086" y="486.161" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_7" type="Jaywalker">
        <trigger_point x="-103.250" y="396.752" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="9" town="Town05">
    <waypoint x="37.930" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="-5.250" y="150.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-5.250" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.849" y="398.197" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="165.000" y="405.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="275.000" y="405.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="431.150" y="398.198" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="445.250" y="250.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="471.000" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="530.797" y="224.971" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="487.572" y="503.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="10.229" y="503.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="-5.250" y="128.704" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="347.338" y="405.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="543.250" y="414.737" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_3" type="Jaywalker">
        <trigger_point x="526.273" y="488.983" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_4" type="S7">
        <trigger_point x="257.904" y="503.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_5" type="S3">
        <trigger_point x="96.904" y="503.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
