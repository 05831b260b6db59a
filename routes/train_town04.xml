<routes>
  <route id="0" town="Town04">
    <waypoint x="418.597" y="424.044" z="0.0" pitch="0.0" roll="0.0" yaw="-13.047" />
    <waypoint x="486.000" y="281.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="555.990" y="303.821" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="573.250" y="427.367" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="455.250" y="319.528" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="572.417" y="355.348" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="1" town="Town04">
    <waypoint x="111.412" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="-36.000" y="138.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-105.990" y="116.179" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="7.406" y="-123.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="-5.250" y="100.371" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="-31.858" y="138.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="-123.250" y="27.814" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="2" town="Town04">
    <waypoint x="148.250" y="493.805" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="478.046" y="553.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="148.250" y="511.805" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="217.354" y="553.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="3" town="Town04">
    <waypoint x="116.257" y="418.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="1.750" y="210.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-36.000" y="138.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-105.990" y="116.179" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-123.250" y="-12.338" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="94.257" y="418.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_1" type="DoubleGreen">
        <trigger_point x="1.750" y="179.477" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="-123.250" y="57.458" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="4" town="Town04">
    <waypoint x="402.620" y="281.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="486.000" y="281.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="555.990" y="303.821" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="567.495" y="494.774" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="410.620" y="281.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="497.620" y="281.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="573.159" y="359.953" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="573.250" y="432.950" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="5" town="Town04">
    <waypoint x="-123.250" y="415.861" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="-105.990" y="163.821" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-36.000" y="141.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-5.250" y="229.987" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="-123.250" y="267.861" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="-119.770" y="205.269" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_2" type="S9">
        <trigger_point x="-39.531" y="141.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="6" town="Town04">
    <waypoint x="-5.250" y="307.684" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="144.750" y="485.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-123.250" y="444.938" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="48.468" y="425.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_1" type="S9">
        <trigger_point x="110.468" y="425.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_2" type="S9">
        <trigger_point x="144.750" y="512.449" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_3" type="Jaywalker">
        <trigger_point x="-111.466" y="502.698" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="7" town="Town04">
    <waypoint x="-68.215" y="552.544" z="0.0" pitch="0.0" roll="0.0" yaw="17.021" />
    <waypoint x="550.420" y="538.321" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="113.369" y="556.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="383.369" y="556.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="8" town="Town04">
    <waypoint x="151.750" y="112.581" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="14.795" y="7.739" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="76.750" y="141.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="279.728" y="141.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="-1.750" y="100.390" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="27.080" y="141.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_2" type="S7">
        <trigger_point x="114.080" y="141.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_3" type="S3">
        <trigger_point x="175.080" y="141.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="9" town="Town04">
    <waypoint x="144.750" y="484.095" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="-123.250" y="365.156" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="144.750" y="512.095" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="106.421" y="543.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="-70.828" y="537.331" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="-122.207" y="473.133" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="10" town="Town04">
    <waypoint x="195.432" y="425.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="455.250" y="333.330" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="212.432" y="425.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="337.432" y="425.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="452.298" y="394.434" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="11" town="Town04">
    <waypoint x="-5.250" y="194.717" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="20.694" y="420.172" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="-5.250" y="206.717" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="-5.250" y="314.717" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="12" town="Town04">
    <waypoint x="155.250" y="477.441" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="225.000" y="425.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="437.694" y="414.752" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="455.250" y="243.075" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="170.543" y="425.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="323.543" y="425.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="440.284" y="412.499" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_3" type="DoubleGreen">
        <trigger_point x="455.250" y="319.674" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="13" town="Town04">
    <waypoint x="387.416" y="414.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="225.000" y="414.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="75.024" y="414.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="282.416" y="414.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="221.416" y="414.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="14" town="Town04">
    <waypoint x="378.562" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="373.250" y="138.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="298.250" y="210.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.000" y="278.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="148.250" y="359.016" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="444.750" y="100.839" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="261.501" y="278.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="15" town="Town04">
    <waypoint x="19.769" y="0.308" z="0.0" pitch="0.0" roll="0.0" yaw="151.777" />
    <waypoint x="-5.250" y="210.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-5.108" y="381.645" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="-1.834" y="24.366" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_1" type="S7">
        <trigger_point x="-5.250" y="100.929" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="-5.250" y="181.929" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_3" type="S3">
        <trigger_point x="-5.250" y="309.929" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="16" town="Town04">
    <waypoint x="196.216" y="278.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="151.750" y="210.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="151.750" y="15.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="186.216" y="278.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="151.750" y="236.228" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_2" type="DoubleGreen">
        <trigger_point x="151.750" y="176.228" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_3" type="S5">
        <trigger_point x="151.750" y="92.228" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="17" town="Town04">
    <waypoint x="148.250" y="189.835" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="148.250" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="5.250" y="352.410" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="148.250" y="203.835" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="148.250" y="315.835" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_2" type="S9">
        <trigger_point x="148.250" y="380.835" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="50.677" y="414.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="18" town="Town04">
    <waypoint x="114.960" y="414.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="5.250" y="210.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="87.853" y="141.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="43.960" y="414.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="5.250" y="365.683" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_2" type="S9">
        <trigger_point x="5.250" y="179.683" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="19" town="Town04">
    <waypoint x="455.250" y="252.361" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="437.694" y="5.249" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.000" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="91.489" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="455.250" y="96.361" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="369.577" y="-5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="273.577" y="-5.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="20" town="Town04">
    <waypoint x="148.250" y="455.593" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="372.067" y="553.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="148.250" y="512.593" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="288.141" y="553.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="21" town="Town04">
    <waypoint x="16.190" y="15.842" z="0.0" pitch="0.0" roll="0.0" yaw="-44.389" />
    <waypoint x="148.250" y="71.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.000" y="141.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="298.250" y="210.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="364.588" y="281.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="40.385" y="5.286" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_1" type="DoubleGreen">
        <trigger_point x="148.250" y="103.870" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="188.063" y="141.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_3" type="S9">
        <trigger_point x="264.063" y="141.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="22" town="Town04">
    <waypoint x="301.750" y="72.520" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="225.000" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="148.250" y="97.108" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="301.750" y="39.520" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="270.831" y="-1.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="189.831" y="-1.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="148.250" y="27.860" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="23" town="Town04">
    <waypoint x="375.451" y="281.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="451.750" y="210.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="373.250" y="138.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.000" y="138.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="99.037" y="138.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="410.451" y="281.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="381.169" y="138.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="24" town="Town04">
    <waypoint x="298.250" y="28.788" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="298.250" y="210.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.000" y="278.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="148.250" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="148.250" y="485.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="171.059" y="553.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="186.224" y="278.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="148.250" y="485.968" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="25" town="Town04">
    <waypoint x="451.750" y="78.050" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="298.250" y="71.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="376.501" y="141.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="451.750" y="43.050" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="339.769" y="-1.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="316.113" y="141.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="26" town="Town04">
    <waypoint x="298.250" y="58.406" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="298.250" y="210.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="298.250" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="415.593" y="421.085" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="298.250" y="104.406" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_1" type="S7">
        <trigger_point x="298.250" y="244.406" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="298.250" y="314.406" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="317.096" y="421.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="27" town="Town04">
    <waypoint x="-5.250" y="228.860" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="57.336" y="425.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="-5.250" y="317.860" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="-4.999" y="382.852" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="28" town="Town04">
    <waypoint x="151.750" y="53.011" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="225.000" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="298.250" y="71.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="373.250" y="141.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="444.750" y="191.430" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="151.750" y="39.011" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="196.470" y="5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="298.250" y="30.952" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="29" town="Town04">
    <waypoint x="298.250" y="367.235" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="225.000" y="414.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="151.750" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="76.750" y="278.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-1.750" y="295.719" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="298.250" y="380.235" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="243.277" y="414.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="151.750" y="395.789" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_3" type="S4">
        <trigger_point x="39.597" y="278.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="30" town="Town04">
    <waypoint x="455.250" y="99.411" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="225.000" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="44.567" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="455.250" y="70.411" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="408.628" y="-5.245" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="238.628" y="-5.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="31" town="Town04">
    <waypoint x="-5.250" y="230.613" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="12.306" y="414.751" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.000" y="425.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="329.046" y="425.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="-5.250" y="302.613" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="-3.828" y="389.496" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_2" type="DoubleGreen">
        <trigger_point x="110.396" y="425.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_3" type="S5">
        <trigger_point x="218.396" y="425.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="32" town="Town04">
    <waypoint x="343.910" y="141.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="445.762" y="19.911" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="410.910" y="141.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="451.750" y="94.400" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="33" town="Town04">
    <waypoint x="198.255" y="414.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="19.780" y="407.270" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="76.750" y="281.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="151.750" y="210.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="151.750" y="99.984" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="86.255" y="414.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_1" type="DoubleGreen">
        <trigger_point x="151.750" y="176.307" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="34" town="Town04">
    <waypoint x="298.250" y="31.052" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="373.250" y="141.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="444.750" y="218.245" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="298.250" y="43.052" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_1" type="S8">
        <trigger_point x="298.250" y="104.052" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="347.243" y="141.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_3" type="S4">
        <trigger_point x="410.243" y="141.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="35" town="Town04">
    <waypoint x="148.250" y="313.726" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="225.000" y="421.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="301.750" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="301.750" y="210.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="280.417" y="138.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="230.417" y="421.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_1" type="S7">
        <trigger_point x="301.750" y="315.893" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="36" town="Town04">
    <waypoint x="298.250" y="204.189" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="225.000" y="278.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="102.971" y="278.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="298.250" y="244.189" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="228.823" y="278.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="37" town="Town04">
    <waypoint x="16.110" y="417.523" z="0.0" pitch="0.0" roll="0.0" yaw="33.296" />
    <waypoint x="225.000" y="425.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="437.694" y="414.752" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="455.250" y="155.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="70.601" y="425.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="235.601" y="425.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_2" type="S7">
        <trigger_point x="455.250" y="319.616" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="455.250" y="257.616" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="38" town="Town04">
    <waypoint x="-51.856" y="141.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-5.250" y="210.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="4.294" y="406.472" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="-39.856" y="141.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="-5.250" y="193.631" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="-5.250" y="309.631" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="39" town="Town04">
    <waypoint x="238.881" y="418.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="28.777" y="416.015" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="189.881" y="418.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="105.881" y="418.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
