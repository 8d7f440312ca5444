tarsus_add_module(robot
  SOURCES leg_model.cpp gait.cpp kinematics.cpp dynamics.cpp robot_config.cpp
  DEPS tarsus::core tarsus::shape tomlplusplus::tomlplusplus)
