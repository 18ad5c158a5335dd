add_library(granclock_io STATIC ConfigFile.cpp CountsCsv.cpp Summary.cpp Plot.cpp RunOutput.cpp MdCheckpoint.cpp MdOutputs.cpp MdRunFiles.cpp)
add_library(granclock::io ALIAS granclock_io)
target_link_libraries(granclock_io PUBLIC granclock::physics nlohmann_json::nlohmann_json
                      PRIVATE tomlplusplus::tomlplusplus PkgConfig::XXHASH granclock::warnings)
