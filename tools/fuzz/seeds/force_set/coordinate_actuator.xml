<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <ForceSet name="extra">
    <objects>
      <CoordinateActuator name="extra_q2">
        <coordinate>q2</coordinate>
        <optimal_force>10</optimal_force>
        <min_control>-Inf</min_control>
      </CoordinateActuator>
      <PointActuator name="push">
        <body>b</body>
        <point>0 0.1 0</point>
        <direction>1 0 0</direction>
      </PointActuator>
      <TorqueActuator name="twist">
        <bodyA>a</bodyA>
        <bodyB>b</bodyB>
        <axis>0 0 1</axis>
      </TorqueActuator>
    </objects>
  </ForceSet>
</OpenSimDocument>
