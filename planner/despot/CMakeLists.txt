# socnav::despot: DESPOT (Somani et al. 2013; Ye et al. 2017) as templates over a model concept,
# and the particle belief. Header-only: each model instantiates them.
add_library(socnav_despot INTERFACE)
add_library(socnav::despot ALIAS socnav_despot)
target_include_directories(socnav_despot INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(socnav_despot INTERFACE socnav::hal)

add_subdirectory(benchmarks)
