# render benchmarks (bench/README.md): the a4-storyboard PDF of a 10-minute 120 fps
# motion, tree included, within 30 s. bench_comic.sh builds the motion and
# times it; render_bench FILE.bvh times the stages through the library.
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE dyncomic::pipeline benchmark::benchmark)
# The shipped layout and template it draws with.
target_compile_definitions(render_bench PRIVATE DYNCOMIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
