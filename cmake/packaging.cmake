# The Debian package of the service (`cpack -G DEB` in the build directory;
# scripts/package-test.sh builds, installs and runs it). docs/deployment.md
# says what it installs and how an admin runs it.
#
# One package, seaprop, with the three programs: they link the same shared
# libraries (gRPC, protobuf, yaml-cpp, spdlog; the server adds SQLite), so a
# split would save no dependencies, and the server, its workers and the CLI
# of one host are then always of one build (one API and physics version).
#
#   /usr/bin/seaprop, seaprop-server, seaprop-worker
#   /lib/systemd/system/seaprop-server.service, seaprop-worker.service
#   /etc/seaprop/server.yaml, worker.yaml (conffiles: kept on upgrade and remove)
#   /usr/share/bash-completion/completions/seaprop (seaprop completion bash)
#   /usr/share/man/man1/seaprop.1.gz (help2man of seaprop --help)
#   /usr/share/seaprop/examples/, data/ (the example cases and the hull files they read)
#   /usr/share/doc/seaprop/ (README, deployment, architecture; examples -> ../../seaprop/examples)
# The maintainer scripts (deploy/debian/) create the seaprop user, its
# directories and a worker token for the local server.

# `cpack` installs without building first: scripts/package-test.sh builds the
# package_contents target, so the package never waits for the tests.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY TRUE)

install(TARGETS seaprop seaprop-server seaprop-worker RUNTIME DESTINATION bin)
install(FILES ${CMAKE_SOURCE_DIR}/deploy/seaprop-server.service ${CMAKE_SOURCE_DIR}/deploy/seaprop-worker.service
        DESTINATION /lib/systemd/system)
install(FILES ${CMAKE_SOURCE_DIR}/deploy/server.example.yaml DESTINATION /etc/seaprop RENAME server.yaml)
install(FILES ${CMAKE_SOURCE_DIR}/deploy/worker.example.yaml DESTINATION /etc/seaprop RENAME worker.yaml)
install(FILES ${SEAPROP_BASH_COMPLETION} DESTINATION share/bash-completion/completions RENAME seaprop)
# The examples name their hull as ../data/geometry/...: the two folders stay
# side by side. Not under /usr/share/doc, which minimal images drop.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/examples/ DESTINATION share/seaprop/examples)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/data/ DESTINATION share/seaprop/data)
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/docs/deployment.md
              ${CMAKE_SOURCE_DIR}/docs/architecture.md
        DESTINATION share/doc/seaprop)
# /usr/share/doc/seaprop/examples -> the examples, where a reader of the docs looks.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/debian)
file(CREATE_LINK ../../seaprop/examples ${CMAKE_BINARY_DIR}/debian/examples SYMBOLIC)
install(FILES ${CMAKE_BINARY_DIR}/debian/examples DESTINATION share/doc/seaprop)

# seaprop(1), made by help2man from `seaprop --help` (every command with its
# example) and --version, so that it says what the binary does.
# Without help2man (deploy/install-deps.sh installs it) the package has no
# man page, and scripts/package-test.sh fails on that.
find_program(SEAPROP_HELP2MAN help2man)
add_custom_target(seaprop_man_page)
if(SEAPROP_HELP2MAN)
  set(SEAPROP_MAN_PAGE ${CMAKE_BINARY_DIR}/debian/seaprop.1.gz)
  add_custom_command(OUTPUT ${SEAPROP_MAN_PAGE}
    COMMAND sh -c "\"$1\" --no-info --name \"$2\" \"$3\" | gzip -9n > \"$4.tmp\" && mv \"$4.tmp\" \"$4\""
            sh ${SEAPROP_HELP2MAN} "ship propulsion in waves: cases, runs and results from the command line"
            $<TARGET_FILE:seaprop> ${SEAPROP_MAN_PAGE}
    DEPENDS seaprop
    COMMENT "help2man seaprop > seaprop.1.gz"
    VERBATIM)
  add_custom_target(seaprop_man_page_file DEPENDS ${SEAPROP_MAN_PAGE})
  add_dependencies(seaprop_man_page seaprop_man_page_file)
  install(FILES ${SEAPROP_MAN_PAGE} DESTINATION share/man/man1)
else()
  message(STATUS "help2man not found: the Debian package gets no seaprop(1) (deploy/install-deps.sh installs it)")
endif()

add_custom_target(package_contents)
add_dependencies(package_contents seaprop seaprop-server seaprop-worker seaprop_bash_completion seaprop_man_page)

# dpkg lists these as conffiles: an admin's edits survive upgrades, and only
# purge deletes them.
set(SEAPROP_CONFFILES ${CMAKE_BINARY_DIR}/debian/conffiles)
file(WRITE ${SEAPROP_CONFFILES} "/etc/seaprop/server.yaml\n/etc/seaprop/worker.yaml\n")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME seaprop)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "ship propulsion in waves as a service: server, worker and CLI")
set(CPACK_PACKAGE_DESCRIPTION "seaprop computes thrust, torque, power and propulsive factors of a \
ship's propeller in waves. seaprop-server stores cases and runs in SQLite, seaprop-worker runs \
the propulsion engine, seaprop submits, watches and queries runs. Systemd units for server and worker.")
set(CPACK_PACKAGE_CONTACT "seaprop maintainers <seaprop@localhost>")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The shared libraries' packages, found by dpkg-shlibdeps (dpkg-dev); the
# maintainer scripts use useradd (passwd) and runuser (util-linux).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# libjs-chart.js: the web monitor serves the installed Chart.js
# (http.chartjs, /usr/share/javascript/chart.js/chart.min.js); its pages and
# scripts are in the server binary.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "passwd, util-linux, libjs-chart.js")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${CMAKE_SOURCE_DIR}/deploy/debian/postinst ${CMAKE_SOURCE_DIR}/deploy/debian/prerm
    ${CMAKE_SOURCE_DIR}/deploy/debian/postrm ${SEAPROP_CONFFILES})
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
# The build keeps line tables (-g1) for backtraces; the package does not.
set(CPACK_STRIP_FILES TRUE)
include(CPack)
