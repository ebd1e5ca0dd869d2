# The programs of tests/ and bench/: one executable per file <module>_<name>_<kind>.cpp, named after
# the file, linking the library of its module, crashfit_<module> (the prefix up to the first
# underscore), and `main_library` (GoogleTest's or Google Benchmark's main), so that a program
# builds only what it exercises. Sets <name_var> and <module_var> in the caller.
function(crashfit_module_program src main_library name_var module_var)
  get_filename_component(name ${src} NAME_WE)
  string(REGEX MATCH "^[a-z0-9]+" module ${name})
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE crashfit_${module} ${main_library})
  set(${name_var} ${name} PARENT_SCOPE)
  set(${module_var} ${module} PARENT_SCOPE)
endfunction()
