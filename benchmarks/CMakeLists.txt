add_executable(folar_bench core_bench.cpp)
target_link_libraries(folar_bench PRIVATE folar_core benchmark::benchmark)
