# The C++ sources stay clang-format clean (.clang-format at the top): a
# formatting drift fails here, with the file and the line, not in review.
find_program(CLANG_FORMAT clang-format REQUIRED)
add_test(NAME style.clang_format_clean
         COMMAND bash -c "find common services tests bench -name '*.cpp' -o -name '*.h' | sort | xargs '${CLANG_FORMAT}' --dry-run --Werror"
         WORKING_DIRECTORY ${SERVO_SOURCE_DIR})
set_tests_properties(style.clang_format_clean PROPERTIES LABELS "style;process" TIMEOUT 120)
