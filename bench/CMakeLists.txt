# umirope-bench: Google Benchmark, one binary; each shared scene has its Box2D twins.
find_package(benchmark REQUIRED)
find_package(box2d REQUIRED)
file(GLOB UMIROPE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(umirope-bench ${UMIROPE_BENCH_SOURCES})
target_link_libraries(umirope-bench PRIVATE umirope::umirope umirope_tools umirope_warnings box2d::box2d benchmark::benchmark
                                            benchmark::benchmark_main)
