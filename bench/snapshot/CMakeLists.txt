# Snapshot stage reports (see docs/method.md, "What the pictures show"):
# - dyncomic_picture_report FILE.bvh...: what the trajectories, reading
#   direction and page fill of real motions' comics show, per dataset.
add_executable(dyncomic_picture_report picture_report.cpp)
target_link_libraries(dyncomic_picture_report PRIVATE dyncomic::pipeline)
target_compile_definitions(dyncomic_picture_report PRIVATE DYNCOMIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
