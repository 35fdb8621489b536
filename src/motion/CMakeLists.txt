dyncomic_stage(motion
  SOURCES bvh_reader.cpp forward_kinematics.cpp frame_sampling.cpp normalize.cpp load.cpp
  DEPENDS dyncomic::common Eigen3::Eigen
  PRIVATE_LIBS FastFloat::fast_float)
