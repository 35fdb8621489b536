dyncomic_stage(motion
  SOURCES bvh_reader.cpp forward_kinematics.cpp normalize.cpp
  DEPENDS dyncomic::common
  PRIVATE_LIBS FastFloat::fast_float)
