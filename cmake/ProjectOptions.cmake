# Warnings and sanitizers for the project's own targets (never for third-party code).
add_library(flightsim_options INTERFACE)
target_compile_options(flightsim_options INTERFACE -Wall -Wextra -Werror -Wshadow -Wnon-virtual-dtor)

if(FLIGHTSIM_SANITIZE)
  list(JOIN FLIGHTSIM_SANITIZE "," _san)
  target_compile_options(flightsim_options INTERFACE -fsanitize=${_san} -fno-omit-frame-pointer
                         -fno-sanitize-recover=all)
  target_link_options(flightsim_options INTERFACE -fsanitize=${_san})
  # GCC's -Wmaybe-uninitialized gives false positives on instrumented code (the sanitizers'
  # checks split the paths it analyses; seen here on std::optional<Eigen::Matrix> and std::regex).
  # The release build keeps the warning as an error, so real cases are still caught there.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(flightsim_options INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()

# GCC 12's -Wrestrict fires on std::string operator+ with a literal at -O2/-O3 inside libstdc++
# itself (GCC bug 105329, fixed in GCC 13): a false positive we cannot fix in our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(flightsim_options INTERFACE -Wno-restrict)
endif()

# Hardening, as Debian builds its packages (dpkg-buildflags): fortified libc calls, stack
# protector, full RELRO. Not in Debug (_FORTIFY_SOURCE needs optimization) nor under sanitizers.
if(NOT FLIGHTSIM_SANITIZE)
  target_compile_options(flightsim_options INTERFACE -fstack-protector-strong
                         $<$<NOT:$<CONFIG:Debug>>:-D_FORTIFY_SOURCE=2>)
  target_link_options(flightsim_options INTERFACE -Wl,-z,relro,-z,now)
endif()

# The programs that fly: the fdm library is compiled into them at link time in Release builds
# (fdm/CMakeLists.txt, FLIGHTSIM_LTO); any other program links its ordinary code.
function(flightsim_link_fdm_optimized target)
  set_property(TARGET ${target} PROPERTY FLIGHTSIM_LINK_FDM_OPTIMIZED ON)
endfunction()
