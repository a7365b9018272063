# folar_precompute: the lookup tables of docs/method.md section 3 and their cache.
add_library(folar_precompute
  ilsm.cpp
  lsm.cpp
  raymap.cpp
  table_sizing.cpp
  tables.cpp)
target_include_directories(folar_precompute PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(folar_precompute PUBLIC folar_core)
