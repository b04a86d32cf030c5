# gaitswarm_core: the model, the swarm, IK-PSO, the files, the jobs, the robot link and the physics check. Eigen,
# Qt6::Core, Qt6::Concurrent (core/jobs), Qt6::SerialPort (core/link) and, behind their own headers, Box2D and MuJoCo
# (core/sim) and urdfdom (core/urdf): no GUI, ever.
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
qt_add_library(gaitswarm_core STATIC
    kinematics/batchworkspace.h
    kinematics/kinematicmodel.h kinematics/kinematicmodel.cpp
    kinematics/robotdescription.h
    kinematics/chainmodel.h kinematics/chainmodel.cpp
    kinematics/bipedmodel.h kinematics/bipedmodel.cpp
    kinematics/side.h
    kinematics/modelfactory.h kinematics/modelfactory.cpp
    kinematics/robotvalidation.h kinematics/robotvalidation.cpp
    base/units.h base/enumnames.h
    base/fielderror.h base/fielderror.cpp
    base/fieldtable.h base/fieldtable.cpp
    pso/problem.h
    pso/stopreason.h pso/stopreason.cpp
    pso/psosettings.h pso/psosettings.cpp
    pso/psofields.h pso/psofields.cpp
    pso/localsearch.h pso/localsearch.cpp
    pso/swarm.h pso/swarm.cpp
    pso/psopresets.h pso/psopresets.cpp
    ik/ikgoal.h ik/iksettings.h ik/iksettings.cpp ik/ikresult.h
    ik/ikfields.h ik/ikfields.cpp
    ik/ikproblem.h ik/ikproblem.cpp
    ik/refiner.h ik/refiner.cpp
    ik/refinementhook.h ik/refinementhook.cpp
    ik/reachability.h ik/reachability.cpp
    ik/iksolver.h ik/iksolver.cpp
    ik/ikreport.h ik/ikreport.cpp
    gait/lipm.h
    gait/walkplan.h gait/walkplan.cpp
    gait/gaitparameters.h gait/gaitparameters.cpp
    gait/swingkeyframe.h
    gait/swingoffset.h gait/swingoffset.cpp
    gait/gaitfields.h gait/gaitfields.cpp
    gait/gaitframe.h
    gait/gaitgenerator.h gait/gaitgenerator.cpp
    gait/gaitreport.h gait/gaitreport.cpp
    io/fileio.h io/fileio.cpp
    io/jsonreader.h io/jsonreader.cpp
    io/gaitcheck.h io/gaitcheck.cpp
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
    export/exportoptions.h export/exportoptions.cpp
    export/exportplan.h export/exportplan.cpp
    export/cheader.h export/cheader.cpp
    export/arduinosketch.h export/arduinosketch.cpp
    export/maestroscript.h export/maestroscript.cpp
    export/micropythonmodule.h export/micropythonmodule.cpp
    export/exporter.h export/exporter.cpp
    io/robotfile.h io/robotfile.cpp
    io/projectfile.h io/projectfile.cpp
    io/gaitfile.h io/gaitfile.cpp
    io/fieldjson.h
    jobs/joblane.h jobs/joblane.cpp jobs/revision.h
    jobs/stepgate.h
    jobs/solvejobs.h jobs/solvejobs.cpp
    jobs/gaitjobs.h jobs/gaitjobs.cpp
    jobs/simjobs.h jobs/simjobs.cpp
    jobs/tunejobs.h jobs/tunejobs.cpp
    sim/simsettings.h sim/simsettings.cpp
    sim/simworld.h sim/simworld.cpp sim/simworldengine.h sim/simworldbox2d.cpp sim/simworldmujoco.cpp
    sim/servomodel.h sim/servomodel.cpp
    sim/simrobot.h sim/simrobot.cpp
    sim/simreport.h
    sim/simverdict.h sim/simverdict.cpp
    sim/simulator.h sim/simulator.cpp
    sim/simfile.h sim/simfile.cpp
    sim/simreporttext.h sim/simreporttext.cpp
    urdf/urdfdescription.h
    urdf/urdfreader.h urdf/urdfreader.cpp
    urdf/meshbounds.h urdf/meshbounds.cpp
    urdf/urdftree.h urdf/urdftree.cpp
    urdf/legstructure.h
    urdf/legdetection.h urdf/legdetection.cpp
    urdf/sagittalprojection.h urdf/sagittalprojection.cpp
    urdf/urdfimport.h urdf/urdfimport.cpp
    urdf/urdfimportreport.h urdf/urdfimportreport.cpp
    tune/tunesettings.h tune/tunesettings.cpp
    tune/tuneevaluation.h tune/tuneevaluation.cpp
    tune/tuner.h tune/tuner.cpp
    tune/tunereport.h tune/tunereport.cpp
)
target_include_directories(gaitswarm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitswarm_core PUBLIC Qt6::Core Qt6::Concurrent Qt6::SerialPort Eigen3::Eigen
                                     PRIVATE box2d::box2d mujoco::mujoco PkgConfig::URDFDOM gaitswarm_warnings)
target_compile_definitions(gaitswarm_core PUBLIC QT_NO_KEYWORDS)
set_target_properties(gaitswarm_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

qt_add_resources(gaitswarm_core "gaitswarm_robots"
    PREFIX "/gaitswarm"
    BASE "${PROJECT_SOURCE_DIR}/resources"
    FILES "${PROJECT_SOURCE_DIR}/resources/robots/default-biped.json"
          "${PROJECT_SOURCE_DIR}/resources/projects/default-project.json"
)

# The build enforces the rule: core may link Eigen and Qt's Core, Concurrent and SerialPort, nothing else.
get_target_property(_core_links gaitswarm_core LINK_LIBRARIES)
foreach(_lib IN LISTS _core_links)
  if(_lib MATCHES "Qt6?::(Gui|Widgets|PrintSupport|OpenGL|Quick)|QCustomPlot")
    message(FATAL_ERROR "core/ must stay free of GUI, but links ${_lib}")
  endif()
endforeach()
