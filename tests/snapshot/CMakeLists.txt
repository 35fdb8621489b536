# Tests of the snapshot stage (§4, §5.1). test_poses.h builds hand-made,
# procedural and real motions for them and for the tree tests.
dyncomic_test_suite(snapshot
  SOURCES
    body_analysis_test.cpp
    body_side_test.cpp
    key_pose_selection_test.cpp
    pose_distance_test.cpp
    scene_json_test.cpp
    segmentation_test.cpp
    snapshot_builder_test.cpp
    trajectory_selection_test.cpp
    view_selection_test.cpp
  LIBS dyncomic::snapshot dyncomic_examples dyncomic_test_motion)
