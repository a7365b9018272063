# folar_baseline: the thesis's ray-casting baseline (docs/method.md section 5), on core's density code.
add_library(folar_baseline raymarch.cpp)
target_include_directories(folar_baseline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(folar_baseline PUBLIC folar_core)
