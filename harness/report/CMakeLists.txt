# PNG plots, HTML pages and sample summaries for runs and sweeps; no simulator.
add_library(slamsim_report
  src/HtmlPage.cpp
  src/LinePlot.cpp
  src/ProgressMeter.cpp
  src/RunReport.cpp
  src/SampleSummary.cpp
)
target_include_directories(slamsim_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamsim_report PUBLIC slam_core PRIVATE OpenCV::imgproc)
