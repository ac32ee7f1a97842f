<?xml version="1.0"?>
<!-- skate-hal for the default robot (ANYmal-B-class on passive wheels) against
     skate-robot-emulator over the Skate UDP protocol v1 on the loopback interface. Swapping
     skate-sim for this path is a config change: the host runs the same robot config.
     Joint limits come from the URDF; <safety> sets the timeout, the safe state and the ramp. -->
<skate_hal name="anymal_b_wheels_emulator" format="1">
  <robot config="../robots/anymal_b_wheels.xml"/>
  <driver class="skate::hal::UdpDriver">
    <param name="address" value="127.0.0.1"/>
    <param name="port" value="17400"/>
    <param name="receive_timeout_ms" value="20"/>
    <param name="retries" value="50"/>
  </driver>
  <safety command_timeout_periods="3" damping="2.0" soft_start="0.05" kp_max="1000" kd_max="100"
          position_margin="0" overspeed_factor="1.5" torque_scale="1"/>
</skate_hal>
