# Snapshot stage reports (see docs/method.md, "What the pictures show"):
# - picture_report FILE.bvh...: what the trajectories, reading
#   direction and page fill of real motions' comics show, per dataset.
add_executable(picture_report picture_report.cpp)
target_link_libraries(picture_report PRIVATE dyncomic::pipeline)
target_compile_definitions(picture_report PRIVATE DYNCOMIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
