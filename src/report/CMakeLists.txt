add_library(granclock_report STATIC Document.cpp Claims.cpp ReproduceScale.cpp Figures.cpp ReproduceReport.cpp FluxModelTest.cpp
                             AttractorsSection.cpp MeasuredFluxSection.cpp)
add_library(granclock::report ALIAS granclock_report)
target_link_libraries(granclock_report PUBLIC granclock::io granclock::flux granclock::render PRIVATE granclock::warnings)
