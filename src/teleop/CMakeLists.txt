# Joystick teleoperation (docs/teleoperation.md) and its files: core only in its interface; collision
# checks come in through StepGuard. Its files (trajectory CSV, the joystick mapping) are read and
# written through io.
crplan_module(teleop PUBLIC crplan_core PRIVATE crplan_io yaml-cpp nlohmann_json::nlohmann_json)
