# cmake --install and the Debian package (CPack DEB, deploy/package.sh), FHS
# layout under the prefix:
#   bin/                         every program
#   share/atc-doda/qos/          QoS profiles and their generator
#   share/atc-doda/scenarios/    cases A-D
#   share/atc-doda/models/       the shipped models (not the training runs)
#   share/atc-doda/plots/        gnuplot scripts of atc_experiment and atc_train
#   share/atc-doda/bench/        the decision bench's PyTorch reference
#   share/doc/atc-doda/          the READMEs and the changelog
#   lib/systemd/system/          atc-launcher.service
# Programs find share/atc-doda beside their bin/ (airspace_sim/util/data_dir.h).
include(GNUInstallDirs)

set(ATC_DATA_DESTINATION ${CMAKE_INSTALL_DATADIR}/atc-doda)
# Debian names the documentation directory after the package, not the project.
set(ATC_DOC_DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/atc-doda)
install(TARGETS supervisor airspace_sim aircraft_agent atc_launcher atc_run atc_experiment atc_train atc_soak
                atc_runtime_bench atc_participant_floor atc_core_bench atc_decision_bench atc_decisiveness
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(FILES deploy/qos/clean.xml deploy/qos/noisy.xml deploy/qos/lossy.xml deploy/qos/README.md
              deploy/qos/profile_template.xml.in
        DESTINATION ${ATC_DATA_DESTINATION}/qos)
install(PROGRAMS deploy/qos/make_profile.py deploy/qos/make_profiles.sh DESTINATION ${ATC_DATA_DESTINATION}/qos)
install(DIRECTORY airspace_sim/scenarios/ DESTINATION ${ATC_DATA_DESTINATION}/scenarios
        FILES_MATCHING PATTERN "*.yaml" PATTERN "README.md")
# The shipped models only: the training directories (checkpoints, curves) stay in the repository.
file(GLOB ATC_SHIPPED_MODELS ${PROJECT_SOURCE_DIR}/doda/models/*.model)
install(FILES ${ATC_SHIPPED_MODELS} DESTINATION ${ATC_DATA_DESTINATION}/models)
install(FILES tools/experiment/plots/bars.gp tools/experiment/plots/trajectory.gp doda/train/plot_learning_curve.gp
        DESTINATION ${ATC_DATA_DESTINATION}/plots)
install(PROGRAMS doda/bench/torch_reference.py DESTINATION ${ATC_DATA_DESTINATION}/bench)
install(FILES README.md CHANGELOG.md DESTINATION ${ATC_DOC_DESTINATION})
install(FILES deploy/lan/README.md DESTINATION ${ATC_DOC_DESTINATION} RENAME README.lan.md)
install(FILES doda/README.md DESTINATION ${ATC_DOC_DESTINATION} RENAME README.doda.md)
install(FILES airspace_sim/README.md DESTINATION ${ATC_DOC_DESTINATION} RENAME README.airspace_sim.md)
install(FILES results/README.md DESTINATION ${ATC_DOC_DESTINATION} RENAME README.results.md)

# The launcher's unit names the programs where this install puts them: the
# prefix is known only at install time (CPack installs under /usr).
install(CODE "
  set(ATC_BINDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  set(ATC_DATADIR \"\${CMAKE_INSTALL_PREFIX}/${ATC_DATA_DESTINATION}\")
  set(ATC_DOCDIR \"\${CMAKE_INSTALL_PREFIX}/${ATC_DOC_DESTINATION}\")
  configure_file(${PROJECT_SOURCE_DIR}/deploy/lan/atc-launcher.service.in
                 ${PROJECT_BINARY_DIR}/atc-launcher.service @ONLY)
  file(INSTALL ${PROJECT_BINARY_DIR}/atc-launcher.service
       DESTINATION \"\${CMAKE_INSTALL_PREFIX}/lib/systemd/system\")")

# The Debian package: Depends from dpkg-shlibdeps (Fast DDS, yaml-cpp,
# tinyxml2, zlib, libstdc++ ...), so it installs on any Debian 12 host.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME atc-doda)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "ATC-DODA developers <atc-doda@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Distributed en-route ATC simulation: D2MAV-A agents with DODA over Fast DDS (${ATC_ISA})")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Every aircraft is its own process, flying a deep reinforcement learning speed-advisory\n policy made safer by DODA; the processes talk over DDS (Fast DDS 2.9). Built for the\n ${ATC_ISA} instruction set level: it needs a CPU that has it.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# fast-discovery-server (LAN discovery server), python3 (make_profile.py),
# gnuplot (plots) are used when present.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fastdds-tools, python3, gnuplot-nox")
include(CPack)
