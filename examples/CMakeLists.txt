# The procedural figure behind the shipped examples; tests use it for motions
# with known answers (straight, circle and spiral walks).
add_library(dyncomic_examples STATIC procedural/procedural_motion.cpp)
target_include_directories(dyncomic_examples PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(make_examples procedural/make_examples.cpp)
target_link_libraries(make_examples PRIVATE dyncomic_examples)
