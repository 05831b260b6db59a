<routes>
  <route id="0" town="Town05">
    <waypoint x="221.750" y="448.806" z="0.0" pitch="0.0" roll="0.0" yaw="-90.000" />
    <waypoint x="221.750" y="344.626" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="221.750" y="439.806" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="1" town="Town05">
    <waypoint x="-1.750" y="137.311" z="0.0" pitch="0.0" roll="0.0" yaw="90.000" />
    <waypoint x="63.066" y="201.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="DoubleGreen_0" type="DoubleGreen">
        <trigger_point x="-1.750" y="160.311" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
  <route id="2" town="Town05">
    <waypoint x="145.328" y="1.750" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <waypoint x="221.750" y="-74.371" z="0.0" pitch="0.0" roll="0.0" yaw="0.000" />
    <scenarios>
      <scenario name="S8_0" type="S8">
        <trigger_point x="180.328" y="1.750" z="0.0" yaw="0.0" />
      </scenario>
    </scenarios>
  </route>
</routes>
