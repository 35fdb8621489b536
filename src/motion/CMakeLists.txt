# Assimp, xtensor and libzip stay private to this stage: every reader
# returns the same Motion/Poses types.
dyncomic_stage(motion
  SOURCES motion.cpp bvh_reader.cpp forward_kinematics.cpp frame_sampling.cpp normalize.cpp load.cpp
          motion_format.cpp input_file.cpp assimp_reader.cpp gltf_check.cpp npy_reader.cpp
          skeleton_presets.cpp joint_positions.cpp json_input.cpp poses_json_reader.cpp
  DEPENDS dyncomic::common Eigen3::Eigen
  PRIVATE_LIBS assimp::assimp PkgConfig::LIBZIP
  HEADER_LIBS FastFloat::fast_float xtensor nlohmann_json::nlohmann_json)
