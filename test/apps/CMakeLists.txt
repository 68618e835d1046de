# CLI tests: run the built `polarscan` binary (its path comes in as POLARSCAN_CLI) and check exit codes,
# outputs and the files it writes (read back with polarscan::io).
polarscan_add_test(test_cli SOURCES test_cli.cpp DEPENDS polarscan::io)
target_compile_definitions(test_cli PRIVATE POLARSCAN_CLI="$<TARGET_FILE:polarscan>")
add_dependencies(test_cli polarscan)
