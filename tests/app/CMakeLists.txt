# App tests: QtTest executables driving the real window, view and document session with real mouse and
# keyboard events. Each runs under its own `xvfb-run -a` display when xvfb-run is installed, so plain
# `ctest` works without a desktop; screenshots land in this build folder.
find_program(SEAMSTER_XVFB_RUN xvfb-run)

function(seamster_app_test name)
  add_executable(${name} ${name}.cpp)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE seamster_app_lib Qt6::Test)
  target_compile_definitions(${name} PRIVATE
    SEAMSTER_PATTERNS="${PROJECT_SOURCE_DIR}/patterns"
    SEAMSTER_SCREENSHOTS="${CMAKE_CURRENT_BINARY_DIR}"
    SEAMSTER_APP_EXE="$<TARGET_FILE:seamster>")
  seamster_warnings(${name})
  if(SEAMSTER_XVFB_RUN)
    add_test(NAME ${name} COMMAND ${SEAMSTER_XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:${name}>)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  set(environment "QT_QPA_PLATFORM=xcb")
  if(SEAMSTER_SANITIZE_THREAD)
    # Debian's Qt, GLib, xcb and Mesa are not built with -fsanitize=thread: their own accesses go
    # unwatched, but the malloc, memcmp and pthread calls they make would be intercepted while their
    # futex-based locks (QMutex, QWaitCondition) stay invisible, so every hand-over through Qt's event
    # queue or shared data would look like a race. TSan then ignores calls made from uninstrumented
    # libraries; Seamster's own code, synchronised with std::mutex, std::atomic and joins, is checked.
    list(APPEND environment "TSAN_OPTIONS=ignore_noninstrumented_modules=1")
  endif()
  set_tests_properties(${name} PROPERTIES LABELS app ENVIRONMENT "${environment}" TIMEOUT 180)
endfunction()

seamster_app_test(test_app_session)
seamster_app_test(test_app_editor)
seamster_app_test(test_app_crash_recovery)
add_dependencies(test_app_crash_recovery seamster)
seamster_app_test(test_app_view3d)
seamster_app_test(test_app_sewing)
target_link_libraries(test_app_sewing PRIVATE assimp::assimp)  # reads the exported garment's UVs
seamster_app_test(test_app_body)
seamster_app_test(test_app_placement)
# One sewing run of the arranged skirt, minutes under ThreadSanitizer.
set_tests_properties(test_app_placement PROPERTIES TIMEOUT 600)
# Loading, measuring and building mannequins take seconds each, more on the shared, loaded machine.
set_tests_properties(test_app_body PROPERTIES TIMEOUT 300)
# Three sewing runs of the skirt on a shared, loaded machine take minutes.
set_tests_properties(test_app_sewing PROPERTIES TIMEOUT 900)
