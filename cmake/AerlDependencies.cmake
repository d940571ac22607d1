# Every third-party library comes from Debian's packages (see run.sh for the package names).

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(box2d 2.4 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(benchmark REQUIRED)
find_package(GTest REQUIRED)

# Bullet in double precision (Debian's bullet-float64 build), because PyBullet is built in double:
# the published PyBullet scores the locomotion tasks compare with were obtained in double.
find_package(Bullet REQUIRED CONFIGS BulletConfig-float64.cmake)
add_library(aerl_bullet INTERFACE)
target_include_directories(aerl_bullet SYSTEM INTERFACE "${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR}")
target_compile_definitions(aerl_bullet INTERFACE BT_USE_DOUBLE_PRECISION)
# Only the libraries the suite uses: Debian's float64 build lists BulletInverseDynamics in
# BULLET_LIBRARIES but does not ship it.
target_link_libraries(aerl_bullet INTERFACE BulletDynamics-float64 BulletCollision-float64 LinearMath-float64)
add_library(aerl::bullet ALIAS aerl_bullet)
