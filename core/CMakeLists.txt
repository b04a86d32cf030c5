# The core: the model, the swarm, IK-PSO, the files, the jobs, the robot link and the physics check, one static
# library per folder. Eigen, Qt6::Core, Qt6::Concurrent (core/jobs), Qt6::SerialPort (core/link) and, behind their
# own headers, Box2D and MuJoCo (core/sim) and urdfdom (core/urdf): no GUI, ever. `gaitswarm_core` is all of them.
find_package(Qt6 6.4 REQUIRED COMPONENTS SerialPort)
# Box2D 2.4 (Debian's libbox2d-dev) ships a CMake config with the imported target box2d::box2d.
find_package(box2d 2.4 REQUIRED CONFIG)
# MuJoCo 2.2 (Debian's libmujoco-dev) ships a CMake config with mujoco::mujoco; its types stay inside
# core/sim/simworldmujoco.cpp.
find_package(mujoco 2.2 REQUIRED CONFIG)
# Debian's 2.2.2 config names /usr/include/libqhull_r/ (a build dependency of MuJoCo, not of its users: mujoco.h
# needs no qhull header), which is there only with libqhull-dev: keep the include paths that exist.
get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_mujoco_kept "")
foreach(_dir IN LISTS _mujoco_includes)
  if(EXISTS "${_dir}")
    list(APPEND _mujoco_kept "${_dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mujoco_kept}")
# urdfdom (Debian's liburdfdom-dev) reads URDF files for core/urdf; its types stay inside core/urdf/urdfreader.cpp.
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET GLOBAL urdfdom)

# gaitswarm_core_folder(NAME [USES FOLDER...] [LIBS ...] SOURCES FILE...): the library gaitswarm_NAME of core/NAME,
# which may use the folders it lists and nothing above them: the layers run base; kinematics, pso; ik; gait; io,
# link; export, sim; tune, urdf; jobs. The linker holds it: layer_check_NAME links all of the folder's objects
# (whole archive) with only the folders it uses, so a call into any other folder fails the build; the test
# core_layers holds the includes to the same table (tests/check_core_layers.cmake).
set(GAITSWARM_CORE_FOLDERS "" CACHE INTERNAL "")
function(gaitswarm_core_folder name)
  cmake_parse_arguments(F "" "" "USES;LIBS;SOURCES" ${ARGN})
  qt_add_library(gaitswarm_${name} STATIC ${F_SOURCES})
  target_include_directories(gaitswarm_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  list(TRANSFORM F_USES PREPEND gaitswarm_ OUTPUT_VARIABLE _uses)
  target_link_libraries(gaitswarm_${name} PUBLIC Qt6::Core Eigen3::Eigen ${_uses} ${F_LIBS})
  target_link_libraries(gaitswarm_${name} PRIVATE gaitswarm_warnings)
  target_compile_definitions(gaitswarm_${name} PUBLIC QT_NO_KEYWORDS)
  set_target_properties(gaitswarm_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_executable(layer_check_${name} ${CMAKE_CURRENT_SOURCE_DIR}/layercheck.cpp)
  target_link_libraries(layer_check_${name} PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,gaitswarm_${name}>")
  list(JOIN F_USES "," _joined)
  set(GAITSWARM_CORE_FOLDERS "${GAITSWARM_CORE_FOLDERS};${name}:${_joined}" CACHE INTERNAL "")
endfunction()

gaitswarm_core_folder(base SOURCES
    base/units.h base/enumnames.h
    base/fielderror.h base/fielderror.cpp
    base/plaintext.h base/plaintext.cpp
    base/fieldtable.h base/fieldtable.cpp)
gaitswarm_core_folder(kinematics USES base SOURCES
    kinematics/batchworkspace.h
    kinematics/kinematicmodel.h kinematics/kinematicmodel.cpp
    kinematics/robotdescription.h kinematics/jointtable.h
    kinematics/chainmodel.h kinematics/chainmodel.cpp
    kinematics/bipedmodel.h kinematics/bipedmodel.cpp
    kinematics/side.h
    kinematics/modelfactory.h kinematics/modelfactory.cpp
    kinematics/robotvalidation.h kinematics/robotvalidation.cpp)
gaitswarm_core_folder(pso USES base SOURCES
    pso/problem.h
    pso/stopreason.h pso/stopreason.cpp
    pso/psosettings.h pso/psosettings.cpp
    pso/psofields.h pso/psofields.cpp
    pso/localsearch.h pso/localsearch.cpp
    pso/swarm.h pso/swarm.cpp
    pso/psopresets.h pso/psopresets.cpp)
gaitswarm_core_folder(ik USES base kinematics pso SOURCES
    ik/ikgoal.h ik/iksettings.h ik/iksettings.cpp ik/ikresult.h
    ik/ikfields.h ik/ikfields.cpp
    ik/ikproblem.h ik/ikproblem.cpp
    ik/refiner.h ik/refiner.cpp
    ik/refinementhook.h ik/refinementhook.cpp
    ik/reachability.h ik/reachability.cpp
    ik/iksolver.h ik/iksolver.cpp
    ik/ikreport.h ik/ikreport.cpp)
gaitswarm_core_folder(gait USES base ik kinematics pso SOURCES
    gait/lipm.h
    gait/walkplan.h gait/walkplan.cpp
    gait/gaitparameters.h gait/gaitparameters.cpp
    gait/swingkeyframe.h
    gait/swingoffset.h gait/swingoffset.cpp
    gait/gaitfields.h gait/gaitfields.cpp
    gait/gaitframe.h
    gait/gaitgenerator.h gait/gaitgenerator.cpp
    gait/gaitreport.h gait/gaitreport.cpp)
gaitswarm_core_folder(io USES base gait ik kinematics pso SOURCES
    io/fileio.h io/fileio.cpp
    io/jsonreader.h io/jsonreader.cpp
    io/gaitcheck.h io/gaitcheck.cpp
    io/robotfile.h io/robotfile.cpp
    io/projectfile.h io/projectfile.cpp
    io/projectsizing.h io/projectsizing.cpp
    io/gaitfile.h io/gaitfile.cpp
    io/fieldjson.h)
gaitswarm_core_folder(link USES base gait kinematics LIBS PUBLIC Qt6::SerialPort SOURCES
    link/servomap.h link/servomap.cpp
    link/linkprotocol.h link/linkprotocol.cpp
    link/servounits.h link/servounits.cpp
    link/statusreply.h
    link/dynamixel1.h link/dynamixel1.cpp
    link/dynamixel2.h link/dynamixel2.cpp
    link/maestro.h link/maestro.cpp
    link/ssc32.h link/ssc32.cpp
    link/textprotocol.h link/textprotocol.cpp
    link/replysplitter.h link/replysplitter.cpp
    link/servotable.h link/servotable.cpp
    link/linkcodec.h link/linkcodec.cpp
    link/motionguard.h link/motionguard.cpp
    link/linksafety.h link/linksafety.cpp
    link/linkwriter.h link/linkwriter.cpp
    link/streamreport.h link/linksettings.h
    link/streamworker.h link/streamworker.cpp link/streamworkercontrols.cpp link/streamworkerreads.cpp
    link/streamworkerwrites.cpp
    link/gaitstreamer.h link/gaitstreamer.cpp
    link/dryrun.h link/dryrun.cpp
    link/streamrefusal.h link/streamrefusal.cpp)
gaitswarm_core_folder(export USES base gait link SOURCES
    export/codetext.h export/codetext.cpp
    export/exportoptions.h export/exportoptions.cpp
    export/exportplan.h export/exportplan.cpp
    export/cheader.h export/cheader.cpp
    export/arduinosketch.h export/arduinosketch.cpp
    export/maestroscript.h export/maestroscript.cpp
    export/micropythonmodule.h export/micropythonmodule.cpp
    export/exporter.h export/exporter.cpp)
gaitswarm_core_folder(sim USES base gait io kinematics pso LIBS PRIVATE box2d::box2d mujoco::mujoco SOURCES
    sim/simsettings.h sim/simsettings.cpp
    sim/simworld.h sim/simworld.cpp sim/simworldengine.h sim/simworldbox2d.cpp sim/simworldmujoco.cpp
    sim/servomodel.h sim/servomodel.cpp
    sim/simrobot.h sim/simrobot.cpp
    sim/simreport.h
    sim/simverdict.h sim/simverdict.cpp
    sim/simulator.h sim/simulator.cpp
    sim/simfile.h sim/simfile.cpp
    sim/simreporttext.h sim/simreporttext.cpp)
gaitswarm_core_folder(tune USES base gait kinematics pso sim LIBS PUBLIC Qt6::Concurrent SOURCES
    tune/tunesettings.h tune/tunesettings.cpp
    tune/tuneevaluation.h tune/tuneevaluation.cpp
    tune/tuner.h tune/tuner.cpp
    tune/tunereport.h tune/tunereport.cpp)
gaitswarm_core_folder(urdf USES base io kinematics LIBS PRIVATE PkgConfig::URDFDOM SOURCES
    urdf/urdfdescription.h
    urdf/urdfreader.h urdf/urdfreader.cpp
    urdf/meshbounds.h urdf/meshbounds.cpp
    urdf/urdftree.h urdf/urdftree.cpp
    urdf/legstructure.h
    urdf/legdetection.h urdf/legdetection.cpp
    urdf/sagittalprojection.h urdf/sagittalprojection.cpp
    urdf/urdfimport.h urdf/urdfimport.cpp
    urdf/urdfimportreport.h urdf/urdfimportreport.cpp)
gaitswarm_core_folder(jobs USES gait ik kinematics pso sim tune LIBS PUBLIC Qt6::Concurrent SOURCES
    jobs/joblane.h jobs/joblane.cpp jobs/revision.h
    jobs/stepgate.h
    jobs/solvejobs.h jobs/solvejobs.cpp
    jobs/gaitjobs.h jobs/gaitjobs.cpp
    jobs/simjobs.h jobs/simjobs.cpp
    jobs/tunejobs.h jobs/tunejobs.cpp)

add_library(gaitswarm_core INTERFACE)
target_link_libraries(gaitswarm_core INTERFACE gaitswarm_base gaitswarm_kinematics gaitswarm_pso gaitswarm_ik gaitswarm_gait gaitswarm_io gaitswarm_link gaitswarm_export gaitswarm_sim gaitswarm_tune gaitswarm_urdf gaitswarm_jobs)

qt_add_resources(gaitswarm_io "gaitswarm_robots"
    PREFIX "/gaitswarm"
    BASE "${PROJECT_SOURCE_DIR}/resources"
    FILES "${PROJECT_SOURCE_DIR}/resources/robots/default-biped.json"
          "${PROJECT_SOURCE_DIR}/resources/projects/default-project.json"
)

# The build enforces the rule: core may link Eigen and Qt's Core, Concurrent and SerialPort, nothing else.
set(_core_links "")
foreach(_folder IN ITEMS base kinematics pso ik gait io link export sim tune urdf jobs)
  get_target_property(_links gaitswarm_${_folder} LINK_LIBRARIES)
  list(APPEND _core_links ${_links})
endforeach()
foreach(_lib IN LISTS _core_links)
  if(_lib MATCHES "Qt6?::(Gui|Widgets|PrintSupport|OpenGL|Quick)|QCustomPlot")
    message(FATAL_ERROR "core/ must stay free of GUI, but links ${_lib}")
  endif()
endforeach()
