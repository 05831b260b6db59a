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
        <trigger_point x="3.482" y="9.879" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="1" town="Town02">
    <waypoint x="-1.500" y="108.096" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="154.597" y="3.729" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="-1.258" y="148.085" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="49.690" y="171.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="86.500" y="35.939" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="2" town="Town02">
    <waypoint x="83.500" y="108.996" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="163.590" y="163.591" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.531" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="168.500" y="39.716" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="166.433" y="160.243" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="134.340" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="3" town="Town02">
    <waypoint x="62.498" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="8.531" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.468" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="162.193" y="160.713" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="168.211" y="21.832" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="168.500" y="101.817" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="4" town="Town02">
    <waypoint x="133.571" y="171.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="14.220" y="0.971" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="147.565" y="171.324" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="171.500" y="120.835" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S9_2" type="S9">
        <trigger_point x="120.465" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="5" town="Town02">
    <waypoint x="2.385" y="158.449" z="0.0" pitch="0.0" roll="0.0" yaw="58.716" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="132.877" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="49.752" y="171.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="86.500" y="119.877" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="6" town="Town02">
    <waypoint x="36.596" y="168.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="42.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-1.500" y="63.049" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="10.734" y="163.418" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_1" type="S8">
        <trigger_point x="50.095" y="86.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="86.500" y="35.537" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_3" type="S3">
        <trigger_point x="40.168" y="-1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="7" town="Town02">
    <waypoint x="132.578" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.410" y="6.409" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="116.637" y="171.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S9_0" type="S9">
        <trigger_point x="120.578" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="-0.609" y="18.644" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="8" town="Town02">
    <waypoint x="42.838" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="8.531" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="171.500" y="140.878" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="35.838" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="17.626" y="2.835" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S7_2" type="S7">
        <trigger_point x="83.500" y="49.860" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_3" type="S6">
        <trigger_point x="129.228" y="171.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="9" town="Town02">
    <waypoint x="32.769" y="-1.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="42.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.469" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="126.962" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="4.708" y="8.279" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="134.196" y="86.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="158.527" y="163.966" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="10" town="Town02">
    <waypoint x="86.500" y="136.165" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="31.877" y="171.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="86.500" y="120.165" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="34.795" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="-1.500" y="126.576" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="11" town="Town02">
    <waypoint x="86.500" y="66.404" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="6.410" y="6.409" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.410" y="163.590" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="10.659" y="6.642" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="86.500" y="35.404" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_1" type="S6">
        <trigger_point x="0.745" y="14.735" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="11.458" y="167.556" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="12" town="Town02">
    <waypoint x="86.500" y="64.056" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="6.410" y="6.409" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="152.047" y="167.281" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="-1.500" y="49.631" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_1" type="DoubleGreen">
        <trigger_point x="50.000" y="86.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="168.500" y="102.378" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="13" town="Town02">
    <waypoint x="168.500" y="103.219" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="8.532" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="108.505" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="168.500" y="120.219" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="1.500" y="120.545" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="14" town="Town02">
    <waypoint x="165.078" y="161.976" z="0.0" pitch="0.0" roll="0.0" yaw="-49.334" />
    <waypoint x="163.590" y="6.410" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="1.500" y="73.090" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="171.330" y="147.501" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="120.150" y="-1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="15" town="Town02">
    <waypoint x="116.564" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.469" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="69.173" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="120.032" y="168.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="16" town="Town02">
    <waypoint x="146.717" y="171.407" z="0.0" pitch="0.0" roll="0.0" yaw="-4.792" />
    <waypoint x="163.590" y="6.410" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="171.500" y="54.013" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="161.870" y="4.832" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S8_1" type="S8">
        <trigger_point x="83.500" y="50.001" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="17" town="Town02">
    <waypoint x="5.600" y="12.088" z="0.0" pitch="0.0" roll="0.0" yaw="-55.992" />
    <waypoint x="161.468" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="168.500" y="109.087" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="21.063" y="1.915" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="168.219" y="21.873" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="18" town="Town02">
    <waypoint x="86.500" y="127.661" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="127.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.590" y="6.410" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.469" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="55.798" y="168.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="119.531" y="-1.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_1" type="Jaywalker">
        <trigger_point x="154.103" y="166.492" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="19" town="Town02">
    <waypoint x="159.794" y="3.251" z="0.0" pitch="0.0" roll="0.0" yaw="-145.734" />
    <waypoint x="6.410" y="6.409" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="74.000" y="171.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="-1.427" y="23.547" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="-1.500" y="110.545" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="10.953" y="167.245" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="20" town="Town02">
    <waypoint x="33.444" y="168.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="42.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.590" y="163.591" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="144.509" y="-1.499" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="5.274" y="157.417" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="83.500" y="134.630" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="171.417" y="146.538" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_3" type="S2">
        <trigger_point x="171.500" y="55.541" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="21" town="Town02">
    <waypoint x="109.710" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.469" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.532" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.531" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="131.645" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="168.451" y="24.018" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="152.979" y="166.947" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S6_2" type="S6">
        <trigger_point x="7.747" y="160.641" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="22" town="Town02">
    <waypoint x="168.500" y="122.288" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.531" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="31.237" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="168.500" y="138.288" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_1" type="DoubleGreen">
        <trigger_point x="86.500" y="120.024" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="49.694" y="1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="23" town="Town02">
    <waypoint x="37.835" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.410" y="6.409" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.933" y="5.899" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="86.500" y="34.794" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="1.886" y="12.423" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="24" town="Town02">
    <waypoint x="83.500" y="111.849" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="163.590" y="163.591" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="171.500" y="105.311" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="171.500" y="120.480" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_1" type="DoubleGreen">
        <trigger_point x="120.113" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_2" type="Jaywalker">
        <trigger_point x="147.620" y="171.317" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="25" town="Town02">
    <waypoint x="86.500" y="42.088" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="6.410" y="6.409" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="42.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.468" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="131.339" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="4.226" y="8.878" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="DoubleGreen_1" type="DoubleGreen">
        <trigger_point x="49.962" y="86.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="167.530" y="18.768" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="26" town="Town02">
    <waypoint x="86.500" y="68.918" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="161.468" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.469" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.532" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="36.073" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="2.329" y="150.734" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="1.500" y="40.807" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="27" town="Town02">
    <waypoint x="120.732" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.469" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.532" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="1.500" y="58.877" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="135.732" y="86.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="151.925" y="167.317" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_2" type="S5">
        <trigger_point x="2.691" y="151.942" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="28" town="Town02">
    <waypoint x="86.500" y="49.957" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="6.410" y="6.409" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.410" y="163.590" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="30.680" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="4.130" y="9.002" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="50.154" y="171.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="29" town="Town02">
    <waypoint x="83.500" y="32.887" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="83.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="8.532" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="15.478" y="3.695" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="83.500" y="49.887" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="2.076" y="149.706" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="30" town="Town02">
    <waypoint x="37.501" y="171.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.410" y="163.590" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="139.194" y="171.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S6_0" type="S6">
        <trigger_point x="20.027" y="170.936" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="31" town="Town02">
    <waypoint x="-1.500" y="124.145" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="163.590" y="163.591" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="1.500" y="143.628" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="0.207" y="153.942" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="171.394" y="146.848" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_2" type="S4">
        <trigger_point x="83.500" y="134.887" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="Jaywalker_3" type="Jaywalker">
        <trigger_point x="53.728" y="168.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="32" town="Town02">
    <waypoint x="125.683" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.590" y="6.410" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.410" y="6.409" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="159.000" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="Jaywalker_0" type="Jaywalker">
        <trigger_point x="155.363" y="0.785" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="-1.223" y="21.657" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="33" town="Town02">
    <waypoint x="137.322" y="168.500" z="0.0" pitch="0.0" roll="0.0" yaw="180.000" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="6.410" y="163.590" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.590" y="163.591" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="11.000" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="119.322" y="168.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="11.875" y="167.806" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="34" town="Town02">
    <waypoint x="168.400" y="157.056" z="0.0" pitch="0.0" roll="0.0" yaw="-62.089" />
    <waypoint x="163.590" y="6.410" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="-1.500" y="35.774" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S3_0" type="S3">
        <trigger_point x="171.419" y="146.557" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_1" type="S3">
        <trigger_point x="151.144" y="-0.667" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S3_2" type="S3">
        <trigger_point x="55.213" y="-1.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="35" town="Town02">
    <waypoint x="158.880" y="6.286" z="0.0" pitch="0.0" roll="0.0" yaw="36.381" />
    <waypoint x="127.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="24.454" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="168.500" y="49.224" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="36" town="Town02">
    <waypoint x="16.647" y="3.195" z="0.0" pitch="0.0" roll="0.0" yaw="-21.362" />
    <waypoint x="161.468" y="8.531" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="161.469" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="86.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="45.975" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S2_0" type="S2">
        <trigger_point x="162.617" y="9.769" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_1" type="S2">
        <trigger_point x="160.357" y="162.506" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="37" town="Town02">
    <waypoint x="83.500" y="118.259" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="163.590" y="163.591" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="127.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="83.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="52.208" y="1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="171.500" y="119.984" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="35.615" y="83.500" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S2_2" type="S2">
        <trigger_point x="1.500" y="29.230" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="38" town="Town02">
    <waypoint x="168.500" y="139.269" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="8.532" y="161.469" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="42.500" y="86.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="83.500" y="127.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="49.428" y="168.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S5_0" type="S5">
        <trigger_point x="145.424" y="168.480" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S4_1" type="S4">
        <trigger_point x="49.901" y="86.500" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="39" town="Town02">
    <waypoint x="83.500" y="110.304" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="163.590" y="163.591" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="163.590" y="6.410" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="51.513" y="-1.500" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S4_0" type="S4">
        <trigger_point x="83.500" y="134.304" z="0.0" yaw="0.0" />
      </scenario>
      <scenario name="S5_1" type="S5">
        <trigger_point x="165.446" y="161.530" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
