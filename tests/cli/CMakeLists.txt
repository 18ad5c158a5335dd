granclock_add_test(test_cli_flux SOURCES test_cli_flux.cpp LIBS granclock::io LABELS cli e2e)
add_dependencies(test_cli_flux granclock)
granclock_add_test(test_cli_bad_input SOURCES test_cli_bad_input.cpp LIBS granclock::io LABELS cli e2e)
add_dependencies(test_cli_bad_input granclock)
granclock_add_test(test_cli_flux_surface SOURCES test_cli_flux_surface.cpp LIBS granclock::io granclock::flux granclock::md
                   LABELS cli e2e)
add_dependencies(test_cli_flux_surface granclock)
