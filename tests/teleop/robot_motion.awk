# What the simulated robot did, from skate-sim's ground_truth.csv (columns: step, time,
# p_IB x y z, q_IB w x y z, v_IB x y z, ...). Prints one line of figures and exits 1 unless:
#   the torso stayed up (z > 0.4 m from t0 to stop_t1), it went forward more than min_x, turned left by
#   yaw_min..yaw_max rad, and over [stop_t0, stop_t1] it moved less than 0.03 m at under 0.05 m/s.
# Variables (awk -v): t0, min_x, yaw_min, yaw_max, stop_t0, stop_t1.
BEGIN { FS = ","; z_min = 1e9; bad = "" }
NR == 1 { next }
{
  t = $2; x = $3; y = $4; z = $5
  if (t >= t0 && t <= stop_t1 && z < z_min) z_min = z  # after stop_t1 the host may be gone
  yaw = atan2(2 * ($6 * $9 + $7 * $8), 1 - 2 * ($8 * $8 + $9 * $9))
  speed = sqrt($10 * $10 + $11 * $11)
  if (t <= stop_t0) { x_stop = x; y_stop = y; yaw_stop = yaw }
  if (t >= stop_t0 && t <= stop_t1) {
    seen_stop = 1
    if (speed > v_stop_max) v_stop_max = speed
    d = sqrt((x - x_stop) ^ 2 + (y - y_stop) ^ 2)
    if (d > d_stop_max) d_stop_max = d
  }
}
END {
  printf "robot: forward %.3f m, lateral %.3f m, yaw %.3f rad at t %.1f s; lowest torso %.3f m; " \
         "in [%.0f, %.0f] s moved %.4f m, top speed %.4f m/s\n", x_stop, y_stop, yaw_stop,
         stop_t0, z_min, stop_t0, stop_t1, d_stop_max, v_stop_max
  if (!seen_stop) bad = bad " no-samples-in-stop-window"
  if (z_min <= 0.4) bad = bad " fell"
  if (x_stop <= min_x) bad = bad " not-forward"
  if (yaw_stop < yaw_min || yaw_stop > yaw_max) bad = bad " wrong-yaw"
  if (d_stop_max >= 0.03 || v_stop_max >= 0.05) bad = bad " not-stopped"
  if (bad != "") { print "FAILED:" bad; exit 1 }
}
