<?xml version="1.0"?>
<!-- Flat floor, the regression default: μ 0.8, standard gravity, 50 solver iterations. -->
<skate_world name="flat" format="1">
  <gravity value="0 0 -9.81"/>
  <solver iterations="50" contact_erp="0.2" joint_erp="0.2" friction_erp="0.2" cfm="0" warmstart="true"/>
  <ground height="0" friction="0.8"/>
</skate_world>
