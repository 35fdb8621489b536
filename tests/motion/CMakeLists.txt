dyncomic_test_suite(motion
  SOURCES bvh_reader_test.cpp forward_kinematics_test.cpp normalize_test.cpp
          reference_positions_test.cpp examples_test.cpp scene_and_array_test.cpp
  LIBS dyncomic::motion dyncomic_examples dyncomic_test_motion PkgConfig::LIBZIP)
