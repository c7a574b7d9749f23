# Joystick teleoperation (docs/teleoperation.md): core only; collision checks come in through StepGuard.
crplan_module(teleop PUBLIC crplan_core)
