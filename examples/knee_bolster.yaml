# A frontal test with a knee bolster that moves, written by hand in SI units (docs/scenario.md).
#
# An unbelted occupant (the report's sample body) rides in a car that hits a barrier at 48 km/h
# (30 mph): a 20 g deceleration from 5 to 70 ms. The knee bolster under the instrument panel
# starts 40 mm in front of the knees and is pushed 100 mm rearward by the intruding structure in
# the first 60 ms: a contact surface whose corners move over time (J time-point cards).
# tests/scenario/examples_test.cpp runs it and checks that the knees load the bolster (the
# injury data's knee force, K card), above the report's knee tolerance (1500 lb, 6.7 kN) as an
# unbelted occupant's would, and below what the bolster can push: its spring at the penetration
# limit plus its damping at the crash speed.
#
# Vehicle axes (report 2.3): x forward, y right, z down.
hsri3d_scenario: 1
units: si
title: "FRONTAL 48 KM/H, UNBELTED, KNEE BOLSTER INTRUDING 100 MM"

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
  # The knee bolster: a plane across the car facing the knees (the occupant is on the side
  # opposite the normal (second - middle) x (third - middle)). Its corners at 0 s, at 60 ms
  # (100 mm rearward) and after; between time points they move linearly (report 2.5).
  knee_bolster:
    origin: in_front
    k1: 60 kN/m
    damping: 1000 N s/m
    penetration_limit: 0.12 m
    edge_constant: 0.5
    corners:
      - {time: 0 s, middle: [0.98 m, 0.3 m, 0.85 m], second: [0.98 m, -0.3 m, 0.85 m],
         third: [0.98 m, 0.3 m, 0.45 m]}
      - {time: 0.06 s, middle: [0.88 m, 0.3 m, 0.85 m], second: [0.88 m, -0.3 m, 0.85 m],
         third: [0.88 m, 0.3 m, 0.45 m]}
      - {time: 0.2 s, middle: [0.88 m, 0.3 m, 0.85 m], second: [0.88 m, -0.3 m, 0.85 m],
         third: [0.88 m, 0.3 m, 0.45 m]}

injury:
  # The report's injury data reads the knee force from the knee ellipsoid (K card).
  designations: {seat_back: seat_back, seat_cushion: seat_cushion, chest: chest, knee: knee}

initial:
  frame: vehicle
  torso: {position: [0.4928 m, 0 m, 0.4572 m], angles: [0 deg, 20 deg, 0 deg]}
  head: {angles: [0 deg, -15 deg, 0 deg]}
  legs: {angles: [0 deg, 7 deg, 0 deg]}
  vehicle: {velocity: [48 km/h, 0 km/h, 0 km/h]}

vehicle:
  pulses:
    x: {points: [[0 s, 0 g], [0.005 s, -20 g], [0.07 s, -20 g], [0.08 s, 0 g], [0.2 s, 0 g]]}

integration: {max_step: 0.0005 s}
output: {print_step: 0.005 s}
run: {duration: 0.09 s, gravity: standard}
