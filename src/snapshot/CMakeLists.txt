# The snapshot stage: leaf segments (§5.1) and one snapshot of any duration (§4).
dyncomic_stage(snapshot
  SOURCES
    body_analysis.cpp
    body_model.cpp
    body_side.cpp
    floor_path.cpp
    frame_subsample.cpp
    key_pose_selection.cpp
    pose_distance.cpp
    scene2d.cpp
    scene_json.cpp
    segmentation.cpp
    snapshot_builder.cpp
    trajectory_selection.cpp
    view_selection.cpp
  DEPENDS dyncomic::motion nlohmann_json::nlohmann_json)
