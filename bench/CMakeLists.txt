# Benchmarks (Google Benchmark). Each target is one topmod_bench() line; the targets
# and what they measure are described in docs/performance.md.
find_package(benchmark REQUIRED)

# The procedural meshes every benchmark starts from (cube:N, ico:L).
add_library(topmod_bench_meshes STATIC mesh_generator.cpp)
target_link_libraries(topmod_bench_meshes PUBLIC topmod_dlfl)
target_include_directories(topmod_bench_meshes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
topmod_warnings(topmod_bench_meshes)

# topmod_bench(NAME SOURCES... LIBS libs...)
function(topmod_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} topmod_bench_meshes benchmark::benchmark)
  topmod_warnings(${name})
endfunction()

topmod_bench(core_bench SOURCES core_bench.cpp LIBS topmod_dlfl)
topmod_bench(io_bench SOURCES io_bench.cpp LIBS topmod_io)
topmod_bench(remesh_bench SOURCES remesh_bench.cpp LIBS topmod_remesh)
topmod_bench(remesh_conversion_bench SOURCES remesh_conversion_bench.cpp LIBS topmod_remesh)
topmod_bench(highgenus_bench SOURCES highgenus_bench.cpp LIBS topmod_highgenus)
topmod_bench(doc_bench SOURCES doc_bench.cpp LIBS topmod_doc)

topmod_bench(gui_bench SOURCES gui_bench.cpp LIBS topmod_render_offscreen topmod_doc)

add_executable(topmod-meshgen meshgen.cpp)
target_link_libraries(topmod-meshgen PRIVATE topmod_bench_meshes topmod_io)
topmod_warnings(topmod-meshgen)
