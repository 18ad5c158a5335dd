granclock_add_test(test_config_file SOURCES test_config_file.cpp LIBS granclock::io LABELS io)
granclock_add_test(test_config_fuzz SOURCES test_config_fuzz.cpp LIBS granclock::io rapidcheck rapidcheck_gtest LABELS io)
granclock_add_test(test_counts_csv SOURCES test_counts_csv.cpp LIBS granclock::io LABELS io)
granclock_add_test(test_crossings_csv SOURCES test_crossings_csv.cpp LIBS granclock::io LABELS io)
granclock_add_test(test_output_layout SOURCES test_output_layout.cpp LIBS granclock::io LABELS io)
granclock_add_test(test_summary SOURCES test_summary.cpp LIBS granclock::io LABELS io)

# test_xyz_snapshot reads an MD snapshot with ASE (python3-ase, scripts/install-deps). Debian's
# package installs into /usr/bin/python3's dist-packages, which another python3 earlier on PATH
# (pyenv, a virtual environment) does not see: that one is preferred. Override with
# -DGRANCLOCK_PYTHON3=/path/to/python3.
find_program(GRANCLOCK_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(GRANCLOCK_PYTHON3 NAMES python3)
if(GRANCLOCK_PYTHON3)
  execute_process(COMMAND ${GRANCLOCK_PYTHON3} -c "import ase" RESULT_VARIABLE _ase_missing OUTPUT_QUIET ERROR_QUIET)
  if(_ase_missing)
    message(WARNING "${GRANCLOCK_PYTHON3} cannot import ase: test_xyz_snapshot will fail (scripts/install-deps)")
  endif()
else()
  message(WARNING "no python3: test_xyz_snapshot will fail (scripts/install-deps)")
  set(GRANCLOCK_PYTHON3 python3)
endif()
granclock_add_test(test_xyz_snapshot SOURCES test_xyz_snapshot.cpp LIBS granclock::io LABELS io)
target_compile_definitions(test_xyz_snapshot PRIVATE GRANCLOCK_PYTHON3="${GRANCLOCK_PYTHON3}")
granclock_add_test(test_md_checkpoint SOURCES test_md_checkpoint.cpp LIBS granclock::io LABELS io)
