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
        <trigger_point x="572.229" y="354.547" z="0.0" yaw="0.0" />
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
      <scenario name="S5_1" type="S5">
        <trigger_point x="-123.250" y="27.646" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="-80.426" y="-114.923" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="2" town="Town04">
    <waypoint x="294.310" y="546.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="-85.917" y="533.600" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="187.310" y="546.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="-7.690" y="546.750" z="0.0" yaw="0.0" />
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
        <trigger_point x="-123.250" y="57.285" z="0.0" yaw="0.0" />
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
        <trigger_point x="573.168" y="360.120" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="573.250" y="433.117" z="0.0" yaw="0.0" />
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
        <trigger_point x="-123.250" y="268.861" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="-120.253" y="207.210" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_2" type="S9">
        <trigger_point x="-39.213" y="141.750" z="0.0" yaw="0.0" />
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
        <trigger_point x="-111.467" y="502.694" z="0.0" yaw="0.0" />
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
      <scenario name="S3_0" type="S3">
        <trigger_point x="151.750" y="78.581" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_1" type="S8">
        <trigger_point x="-1.750" y="101.193" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_2" type="S7">
        <trigger_point x="114.884" y="141.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_3" type="S3">
        <trigger_point x="175.884" y="141.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="9" town="Town04">
    <waypoint x="155.250" y="511.603" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="225.000" y="425.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="402.826" y="425.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="155.250" y="494.603" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="234.382" y="425.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="328.382" y="425.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="10" town="Town04">
    <waypoint x="455.250" y="325.480" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="486.000" y="281.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="555.990" y="303.821" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="492.964" y="543.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="455.250" y="318.480" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="573.250" y="403.506" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="550.472" y="520.421" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="11" town="Town04">
    <waypoint x="7.910" y="20.603" z="0.0" pitch="0.0" roll="0.0" yaw="-57.601" />
    <waypoint x="225.000" y="1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="377.961" y="1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="23.999" y="6.001" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="235.338" y="1.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="12" town="Town04">
    <waypoint x="148.250" y="332.580" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="148.250" y="485.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="219.690" y="553.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="148.250" y="380.580" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="13" town="Town04">
    <waypoint x="-123.250" y="299.502" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="-105.990" y="163.821" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-36.000" y="141.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-5.250" y="210.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-5.250" y="377.806" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="-122.668" y="216.541" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="-86.503" y="154.530" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="-5.250" y="302.488" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="14" town="Town04">
    <waypoint x="178.685" y="281.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="298.250" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.000" y="414.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="151.750" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.000" y="281.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="301.750" y="257.574" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="264.685" y="281.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="235.629" y="281.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="15" town="Town04">
    <waypoint x="144.750" y="496.382" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="-112.155" y="501.522" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="144.750" y="513.382" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="46.132" y="543.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="-45.863" y="543.043" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="16" town="Town04">
    <waypoint x="24.112" y="-1.732" z="0.0" pitch="0.0" roll="0.0" yaw="157.831" />
    <waypoint x="-36.000" y="138.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-105.990" y="116.179" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-123.250" y="-3.184" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="-1.131" y="22.709" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_1" type="S9">
        <trigger_point x="-5.250" y="100.129" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="-52.615" y="138.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_3" type="S3">
        <trigger_point x="-118.672" y="100.391" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="17" town="Town04">
    <waypoint x="385.400" y="418.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="178.197" y="418.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="364.400" y="418.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="278.400" y="418.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="18" town="Town04">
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
  <route id="19" town="Town04">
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
      <scenario name="S9_2" type="S9">
        <trigger_point x="265.062" y="141.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="20" town="Town04">
    <waypoint x="148.250" y="504.182" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="583.250" y="420.020" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="148.250" y="512.182" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="213.731" y="553.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="282.731" y="553.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="541.330" y="540.286" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="21" town="Town04">
    <waypoint x="440.883" y="394.407" z="0.0" pitch="0.0" roll="0.0" yaw="116.887" />
    <waypoint x="225.000" y="414.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="28.463" y="412.165" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="416.635" y="413.720" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_1" type="S7">
        <trigger_point x="189.717" y="414.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="116.717" y="414.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="22" town="Town04">
    <waypoint x="180.575" y="425.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="437.694" y="414.752" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="486.000" y="281.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="564.926" y="310.620" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="227.575" y="425.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="453.018" y="392.343" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="455.250" y="318.573" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_3" type="S5">
        <trigger_point x="508.909" y="281.758" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="23" town="Town04">
    <waypoint x="-130.566" y="482.209" z="0.0" pitch="0.0" roll="0.0" yaw="76.326" />
    <waypoint x="151.750" y="485.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="84.950" y="418.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="69.950" y="553.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_1" type="S8">
        <trigger_point x="151.750" y="459.503" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="24" town="Town04">
    <waypoint x="151.750" y="385.821" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="151.750" y="210.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.000" y="141.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="301.750" y="71.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="400.725" y="5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="151.750" y="375.821" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_1" type="S8">
        <trigger_point x="264.167" y="141.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="301.750" y="39.641" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="25" town="Town04">
    <waypoint x="223.629" y="418.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="148.250" y="485.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="571.244" y="509.731" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="189.629" y="418.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_1" type="DoubleGreen">
        <trigger_point x="148.250" y="512.061" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="203.610" y="553.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_3" type="S5">
        <trigger_point x="371.610" y="553.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="26" town="Town04">
    <waypoint x="455.250" y="187.438" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="437.694" y="5.249" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.000" y="-5.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-5.250" y="80.132" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="379.422" y="-5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="127.422" y="-5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="55.422" y="-5.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="2.065" y="16.751" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="27" town="Town04">
    <waypoint x="172.757" y="421.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="441.465" y="406.179" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="217.757" y="421.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="351.757" y="421.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="28" town="Town04">
    <waypoint x="1.750" y="203.375" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="87.798" y="1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="1.750" y="179.375" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="28.662" y="4.026" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="29" town="Town04">
    <waypoint x="148.250" y="466.880" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="378.141" y="553.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="148.250" y="511.880" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="173.428" y="553.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="243.428" y="553.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_3" type="S5">
        <trigger_point x="313.428" y="553.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="30" town="Town04">
    <waypoint x="433.511" y="10.869" z="0.0" pitch="0.0" roll="0.0" yaw="39.506" />
    <waypoint x="448.250" y="210.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="486.000" y="281.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="555.990" y="303.821" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="573.250" y="449.375" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="448.250" y="50.410" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_1" type="DoubleGreen">
        <trigger_point x="448.250" y="240.410" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="496.100" y="281.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="568.145" y="317.158" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="31" town="Town04">
    <waypoint x="148.250" y="305.772" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="148.250" y="485.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="178.938" y="553.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="148.250" y="319.772" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_1" type="S7">
        <trigger_point x="148.250" y="380.772" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="32" town="Town04">
    <waypoint x="-39.188" y="553.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="475.548" y="553.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="-20.188" y="553.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_1" type="S7">
        <trigger_point x="112.812" y="553.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="33" town="Town04">
    <waypoint x="98.036" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="92.593" y="141.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="25.458" y="1.499" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_1" type="DoubleGreen">
        <trigger_point x="-1.750" y="100.245" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="34" town="Town04">
    <waypoint x="86.591" y="281.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.000" y="281.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="298.250" y="348.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.000" y="414.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="5.250" y="357.322" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="264.591" y="281.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="69.936" y="414.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="35" town="Town04">
    <waypoint x="98.575" y="425.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="225.000" y="425.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="416.252" y="424.522" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S7_0" type="S7">
        <trigger_point x="111.575" y="425.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="316.575" y="425.250" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="36" town="Town04">
    <waypoint x="409.788" y="138.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="301.750" y="71.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="278.109" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="395.788" y="138.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_1" type="S9">
        <trigger_point x="335.788" y="138.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="301.750" y="38.800" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="37" town="Town04">
    <waypoint x="496.369" y="278.250" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="455.250" y="210.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="455.250" y="105.810" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="489.369" y="278.250" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="455.250" y="206.883" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="38" town="Town04">
    <waypoint x="355.931" y="425.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="486.000" y="281.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="555.990" y="303.821" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="426.726" y="543.250" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="455.250" y="319.285" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="492.203" y="281.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="571.800" y="352.846" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_3" type="S3">
        <trigger_point x="558.149" y="511.474" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="39" town="Town04">
    <waypoint x="431.157" y="4.884" z="0.0" pitch="0.0" roll="0.0" yaw="-147.951" />
    <waypoint x="225.000" y="-1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="148.250" y="71.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="148.250" y="218.246" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="379.403" y="-1.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="189.403" y="-1.750" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="148.250" y="73.287" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
