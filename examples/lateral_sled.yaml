# A lateral sled test, written by hand in SI units (docs/scenario.md).
#
# The sled (the "vehicle") is pushed to the right (+y) by a 15 g, 70 ms pulse, as a car struck on
# its left side is. The occupant (the report's 50th percentile body of the sample run, lap belt
# only) stays behind by its inertia and so moves to the left relative to the sled, into the door
# 25 mm beside its left shoulder. tests/scenario/examples_test.cpp runs it and checks that the
# door engages the left side of the torso and stops it within the door's penetration limit.
#
# Vehicle axes (report 2.3): x forward, y right, z down, origin at the seat's reference point.
hsri3d_scenario: 1
units: si
title: "LATERAL SLED TEST, 15 G, LAP BELT, RIGID DOOR"

segments:
  torso: {mass: 40.98 kg, inertia: [1.444 kg m^2, 1.299 kg m^2, 0.4124 kg m^2],
          lower_joint: 0.2127 m, upper_joint: 0.2921 m}
  head: {parent: torso, joint: neck, mass: 7.145 kg,
         inertia: [0.04149 kg m^2, 0.04994 kg m^2, 0.02497 kg m^2],
         lower_joint: 0.1524 m, upper_joint: 0.1524 m}
  legs: {parent: torso, joint: hip, mass: 22.77 kg,
         inertia: [0.1776 kg m^2, 0.2926 kg m^2, 0.4 kg m^2],
         lower_joint: 0.1842 m, upper_joint: 0.2985 m}

joints:
  neck:
    parent: torso
    child: head
    yaw: {spring: 67.8 N m/rad, stop_spring: 12430 N m/rad, stop_angle: 60 deg, damping: 0.226 N m s/rad}
    pitch: {spring: 67.8 N m/rad, upper_stop_spring: 16950 N m/rad, upper_stop_angle: 70 deg,
            lower_stop_spring: 16950 N m/rad, lower_stop_angle: 70 deg, damping: 0.226 N m s/rad}
    roll: {spring: 67.8 N m/rad, stop_spring: 12430 N m/rad, stop_angle: 50 deg, damping: 0.226 N m s/rad}
  hip:
    parent: torso
    child: legs
    yaw: {spring: 90.4 N m/rad, stop_spring: 12430 N m/rad, stop_angle: 45 deg, damping: 0.226 N m s/rad}
    pitch: {spring: 90.4 N m/rad, upper_stop_spring: 16950 N m/rad, upper_stop_angle: 45 deg,
            lower_stop_spring: 16950 N m/rad, lower_stop_angle: 35 deg, damping: 0.226 N m s/rad}
    roll: {spring: 90.4 N m/rad, stop_spring: 12430 N m/rad, stop_angle: 30 deg, damping: 0.226 N m s/rad}

# Contact ellipsoids, each fixed in a named segment (numbers are given as they are counted).
ellipsoids:
  chest: {segment: torso, center: [0 m, 0 m, -0.1803 m], semiaxes: [0.1168 m, 0.2159 m, 0.1168 m]}
  hip: {segment: torso, center: [0 m, 0 m, 0.1803 m], semiaxes: [0.1168 m, 0.2159 m, 0.1168 m]}
  knee: {segment: legs, center: [0 m, 0 m, 0 m], semiaxes: [0.0762 m, 0.1778 m, 0.0762 m]}
  head: {segment: head, center: [0 m, 0 m, 0 m], semiaxes: [0.108 m, 0.0762 m, 0.1524 m]}
  left_side: {segment: torso, center: [0 m, -0.1346 m, 0 m], semiaxes: [0.1143 m, 0.0889 m, 0.2743 m]}

contacts:
  seat_back:
    origin: behind
    k1: 6516 N/m
    k2: 36610 N/m^2
    k3: 426200 N/m^3
    damping: 175 N s/m
    penetration_limit: 0.381 m
    edge_constant: 0.455
    corners:
      - {time: 0 s, middle: [0.2794 m, 0.2794 m, 0.254 m], second: [0.2794 m, -0.2794 m, 0.254 m],
         third: [0.5613 m, 0.2794 m, 1.013 m]}
  seat_cushion:
    origin: in_front
    k1: 43780 N/m
    k2: 36610 N/m^2
    k3: 426200 N/m^3
    damping: 175 N s/m
    penetration_limit: 0.381 m
    edge_constant: 0.455
    corners:
      - {time: 0 s, middle: [0.2134 m, 0.2794 m, 0.8204 m], second: [0.2134 m, -0.2794 m, 0.8204 m],
         third: [0.9144 m, 0.2794 m, 0.6604 m]}
  # The door: a vertical plane 0.25 m left of the seat's centre line, from the floor to above
  # the shoulder. Corner 1 is the middle one of three consecutive corners; the occupant is on
  # the side opposite the normal (second - middle) x (third - middle), as for the seat.
  door:
    origin: in_front
    k1: 100 kN/m
    damping: 1000 N s/m
    penetration_limit: 0.1 m
    edge_constant: 0.5
    corners:
      - {time: 0 s, middle: [-0.1 m, -0.25 m, 0.9 m], second: [-0.1 m, -0.25 m, -0.3 m],
         third: [0.9 m, -0.25 m, 0.9 m]}

belts:
  left_lap: {anchor: [0.3683 m, -0.2794 m, 0.9144 m], attachment: [0 m, -0.1803 m, 0.1829 m],
             k1: 54730 N/m, damping: 175 N s/m}
  right_lap: {anchor: [0.3683 m, 0.2794 m, 0.9144 m], attachment: [0 m, 0.1803 m, 0.1829 m],
              k1: 54730 N/m, damping: 175 N s/m}

initial:
  frame: vehicle           # positions and angles relative to the sled
  torso: {position: [0.4928 m, 0 m, 0.4572 m], angles: [0 deg, 20 deg, 0 deg]}
  head: {angles: [0 deg, -15 deg, 0 deg]}
  legs: {angles: [0 deg, 7 deg, 0 deg]}

vehicle:
  pulses:
    # The sled's lateral acceleration: a trapezoid of 15 g (the report's g, 9.81456 m/s^2).
    y: {points: [[0 s, 0 g], [0.015 s, 15 g], [0.055 s, 15 g], [0.07 s, 0 g], [0.2 s, 0 g]]}

integration: {max_step: 0.0005 s}
output: {print_step: 0.005 s}
run: {duration: 0.12 s, gravity: 9.81 m/s^2}
