# Built-in plugin libraries; each is a MODULE loaded by name from the XML configs.
skate_add_plugin(skate_skates skates/rolling_skate.cc skates/skate_geometry_util.cc)
skate_add_plugin(skate_estimators estimators/ground_truth_estimator.cc)
skate_add_plugin(skate_planners planners/stand_planner.cc)
skate_add_plugin(skate_controllers controllers/joint_pd_controller.cc)

install(TARGETS skate_skates skate_estimators skate_planners skate_controllers
        LIBRARY DESTINATION ${SKATE_PLUGIN_INSTALL_DIR})
skate_add_plugin(skate_vmc
  controllers/vmc/vmc_controller.cc
  controllers/vmc/virtual_model.cc
  controllers/vmc/contact_force_distribution.cc)
install(TARGETS skate_vmc LIBRARY DESTINATION ${SKATE_PLUGIN_INSTALL_DIR})
skate_add_plugin(skate_skating_planner planners/skating/skating_planner.cc)
install(TARGETS skate_skating_planner LIBRARY DESTINATION ${SKATE_PLUGIN_INSTALL_DIR})
skate_add_plugin(skate_ekf estimators/ekf/ekf_estimator.cc estimators/ekf/leg_odometry_ekf.cc)
install(TARGETS skate_ekf LIBRARY DESTINATION ${SKATE_PLUGIN_INSTALL_DIR})
skate_add_plugin(skate_walking_planner planners/walking/walking_planner.cc)
install(TARGETS skate_walking_planner LIBRARY DESTINATION ${SKATE_PLUGIN_INSTALL_DIR})
