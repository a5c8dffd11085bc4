# A run of several variants, written by hand in SI units (docs/scenario.md).
#
# The report's sample occupant with a three-point belt (left shoulder, both laps) in a 48 km/h
# frontal crash, run three times with more and more slack in the shoulder belt: the first run is
# the whole scenario, each later run (runs:) says only what it changes, as the report's later
# data decks do. `hsri3d run` writes belt_slack_variants-1, -2 and -3.
# tests/scenario/examples_test.cpp runs it and checks that the head goes further forward (by
# more than an inch a run) the more slack the belt has.
#
# Vehicle axes (report 2.3): x forward, y right, z down.
hsri3d_scenario: 1
units: si
title: "FRONTAL 48 KM/H, 3-POINT BELT, SHOULDER SLACK 0 MM"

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

belts:
  left_shoulder: {anchor: [0 m, -0.2413 m, 0 m], attachment: [0 m, -0.0635 m, -0.2794 m],
                  k1: 61290 N/m, damping: 175 N s/m, slack: 0 m}
  left_lap: {anchor: [0.3683 m, -0.2794 m, 0.9144 m], attachment: [0 m, -0.1803 m, 0.1829 m],
             k1: 54730 N/m, damping: 175 N s/m}
  right_lap: {anchor: [0.3683 m, 0.2794 m, 0.9144 m], attachment: [0 m, 0.1803 m, 0.1829 m],
              k1: 54730 N/m, damping: 175 N s/m}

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
run: {duration: 0.12 s, gravity: standard}

runs:
  - title: "FRONTAL 48 KM/H, 3-POINT BELT, SHOULDER SLACK 50 MM"
    belts: {left_shoulder: {slack: 50 mm}}
  - title: "FRONTAL 48 KM/H, 3-POINT BELT, SHOULDER SLACK 100 MM"
    belts: {left_shoulder: {slack: 100 mm}}
