<?xml version="1.0" encoding="UTF-8" ?>
<!-- Residual and reserve actuators of gait10dof18musc on every coordinate but the right leg's
     (musco calibrate, docs/calibrate.md): the right leg's joint moments are then the muscles'
     alone, so what the right-leg muscle parameters do to them is not absorbed by reserves. -->
<OpenSimDocument Version="40000">
	<ForceSet name="reserves_except_right_leg">
		<objects>
			<CoordinateActuator name="reserve_pelvis_tilt">
				<coordinate>pelvis_tilt</coordinate>
				<optimal_force>100</optimal_force>
			</CoordinateActuator>
			<CoordinateActuator name="reserve_pelvis_tx">
				<coordinate>pelvis_tx</coordinate>
				<optimal_force>100</optimal_force>
			</CoordinateActuator>
			<CoordinateActuator name="reserve_pelvis_ty">
				<coordinate>pelvis_ty</coordinate>
				<optimal_force>100</optimal_force>
			</CoordinateActuator>
			<CoordinateActuator name="reserve_lumbar_extension">
				<coordinate>lumbar_extension</coordinate>
				<optimal_force>100</optimal_force>
			</CoordinateActuator>
			<CoordinateActuator name="reserve_hip_flexion_l">
				<coordinate>hip_flexion_l</coordinate>
				<optimal_force>100</optimal_force>
			</CoordinateActuator>
			<CoordinateActuator name="reserve_knee_angle_l">
				<coordinate>knee_angle_l</coordinate>
				<optimal_force>100</optimal_force>
			</CoordinateActuator>
			<CoordinateActuator name="reserve_ankle_angle_l">
				<coordinate>ankle_angle_l</coordinate>
				<optimal_force>100</optimal_force>
			</CoordinateActuator>
		</objects>
		<groups />
	</ForceSet>
</OpenSimDocument>
