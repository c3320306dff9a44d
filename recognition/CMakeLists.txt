# Eigen for the models; liblbfgs (Debian's liblbfgs-dev) fits the softmax emission of
# recognition/kasteren_discriminative.cpp.
pkg_check_modules(LBFGS REQUIRED IMPORTED_TARGET liblbfgs)
file(GLOB COHABIT_RECOGNITION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
cohabit_add_library(cohabit_recognition ALIAS cohabit::recognition
  SOURCES ${COHABIT_RECOGNITION_SOURCES}
  PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::LBFGS)
