# fontconfig only to release its caches at exit (clean leak checks in sanitizer builds).
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
add_executable(test_plot
  plot_test.cc)
target_link_libraries(test_plot PRIVATE granlab_plot PkgConfig::FONTCONFIG GTest::gtest_main)
gtest_discover_tests(test_plot)
# Tiers (tests/README.md): all unit.
granlab_test_tiers(test_plot)
