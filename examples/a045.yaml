# The report's sample run (Table 6, the deck examples/a045.deck with its slips mended), as a
# scenario: `hsri3d convert examples/a045.deck -o examples/a045.yaml`, then commented by hand.
# `hsri3d run examples/a045.yaml` gives the printed pages and time history of the deck, bit for
# bit (tests/scenario/examples_test.cpp). Units are the report's; any unit of the right quantity
# is accepted (docs/scenario.md). Vehicle axes (report 2.3): x forward, y right, z down.
hsri3d_scenario: 1
units: report
title: "2-D VS. 3-D COMPARISON. TEST NO. A-045, SATURATION TEST"

# A cards: mass, principal moments of inertia and the distances from each c.g. to its joints.
# The head hangs from the torso by the neck, the legs by the hip (the 1971 model's three segments).
segments:
  torso:
    mass: 0.234 lb s^2/in
    inertia: [12.78 lb in s^2, 11.5 lb in s^2, 3.65 lb in s^2]
    lower_joint: 8.375 in
    upper_joint: 11.5 in
  head:
    parent: torso
    joint: neck
    mass: 0.0408 lb s^2/in
    inertia: [0.3672 lb in s^2, 0.442 lb in s^2, 0.221 lb in s^2]
    lower_joint: 6 in
    upper_joint: 6 in
  legs:
    parent: torso
    joint: hip
    mass: 0.13 lb s^2/in
    inertia: [1.572 lb in s^2, 2.59 lb in s^2, 3.54 lb in s^2]
    lower_joint: 7.25 in
    upper_joint: 11.75 in

# C and D cards: joint springs (linear up to the stop angle, then the stop spring as well) and
# viscous damping, about the joint's yaw, pitch and roll axes (report 2.7).
joints:
  neck:
    parent: torso
    child: head
    yaw:
      spring: 600 in lb/rad
      stop_spring: 110000 in lb/rad
      stop_angle: 60 deg
      damping: 2 in lb s/rad
    roll:
      spring: 600 in lb/rad
      stop_spring: 110000 in lb/rad
      stop_angle: 50 deg
      damping: 2 in lb s/rad
    pitch:
      spring: 600 in lb/rad
      upper_stop_spring: 150000 in lb/rad
      upper_stop_angle: 70 deg
      lower_stop_spring: 150000 in lb/rad
      lower_stop_angle: 70 deg
      damping: 2 in lb s/rad
  hip:
    parent: torso
    child: legs
    yaw:
      spring: 800 in lb/rad
      stop_spring: 110000 in lb/rad
      stop_angle: 45 deg
      damping: 2 in lb s/rad
    roll:
      spring: 800 in lb/rad
      stop_spring: 110000 in lb/rad
      stop_angle: 30 deg
      damping: 2 in lb s/rad
    pitch:
      spring: 800 in lb/rad
      upper_stop_spring: 150000 in lb/rad
      upper_stop_angle: 45 deg
      lower_stop_spring: 150000 in lb/rad
      lower_stop_angle: 35 deg
      damping: 2 in lb s/rad

# B cards: contact ellipsoids fixed in the segments; numbers as on the deck (the K card names the
# chest and knee ellipsoids by them).
ellipsoids:
  chest:
    number: 1
    segment: torso
    center: [0 in, 0 in, -7.1 in]
    semiaxes: [4.6 in, 8.5 in, 4.6 in]
  right_side:
    number: 5
    segment: torso
    center: [0 in, 5.3 in, 0 in]
    semiaxes: [4.5 in, 3.5 in, 10.8 in]
  left_side:
    number: 6
    segment: torso
    center: [0 in, -5.3 in, 0 in]
    semiaxes: [4.5 in, 3.5 in, 10.8 in]
  hip:
    number: 2
    segment: torso
    center: [0 in, 0 in, 7.1 in]
    semiaxes: [4.6 in, 8.5 in, 4.6 in]
  knee:
    number: 3
    segment: legs
    center: [0 in, 0 in, 0 in]
    semiaxes: [3 in, 7 in, 3 in]
  head:
    number: 4
    segment: head
    center: [0 in, 0 in, 0 in]
    semiaxes: [4.25 in, 3 in, 6 in]

# J cards: the seat's contact surfaces. Each is a parallelogram through three corners (the middle
# one first) at each time point, with the load-deflection law of 2.4 (k1 d + k2 d^2 + k3 d^3,
# damping ramped in over the first inch), an edge constant (2.5.2) and a penetration limit.
contacts:
  back_seat:
    number: 1
    origin: behind
    k1: 37.21 lb/in
    k2: 5.31 lb/in^2
    k3: 1.57 lb/in^3
    damping: 1 lb s/in
    penetration_limit: 15 in
    edge_constant: 0.455
    saturation_force: 0 lb
    unloading_slope: 0 lb/in
    corners:
      - time: 0 s
        middle: [11 in, 11 in, 10 in]
        second: [11 in, -11 in, 10 in]
        third: [22.1 in, 11 in, 39.9 in]
  seat_cushion:
    number: 2
    origin: in_front
    k1: 250 lb/in
    k2: 5.31 lb/in^2
    k3: 1.57 lb/in^3
    damping: 1 lb s/in
    penetration_limit: 15 in
    edge_constant: 0.455
    saturation_force: 0 lb
    unloading_slope: 0 lb/in
    corners:
      - time: 0 s
        middle: [8.4 in, 11 in, 32.3 in]
        second: [8.4 in, -11 in, 32.3 in]
        third: [36 in, 11 in, 26 in]
  left_pan_edge:
    number: 3
    origin: behind
    k1: 0.1 lb/in
    k2: 0 lb/in^2
    k3: 0 lb/in^3
    damping: 1 lb s/in
    penetration_limit: 25 in
    edge_constant: 0.375
    saturation_force: 0 lb
    unloading_slope: 0 lb/in
    corners:
      - time: 0 s
        middle: [36 in, -11 in, 26 in]
        second: [8.4 in, -11 in, 32.3 in]
        third: [38.3 in, -11 in, 35.7 in]
  right_pan_edge:
    number: 4
    origin: behind
    k1: 250 lb/in
    k2: 0 lb/in^2
    k3: 0 lb/in^3
    damping: 1 lb s/in
    penetration_limit: 1 in
    edge_constant: 0.375
    saturation_force: 0 lb
    unloading_slope: 0 lb/in
    corners:
      - time: 0 s
        middle: [36 in, 11 in, 26 in]
        second: [8.4 in, 11 in, 32.3 in]
        third: [38.3 in, 11 in, 35.7 in]
  left_back_edge:
    number: 5
    origin: behind
    k1: 0.1 lb/in
    k2: 0 lb/in^2
    k3: 0 lb/in^3
    damping: 1 lb s/in
    penetration_limit: 25 in
    edge_constant: 0.46
    saturation_force: 0 lb
    unloading_slope: 0 lb/in
    corners:
      - time: 0 s
        middle: [11 in, -11 in, 10 in]
        second: [22.1 in, -11 in, 39.9 in]
        third: [1.7 in, -11 in, 13.8 in]
  right_back_edge:
    number: 6
    origin: behind
    k1: 250 lb/in
    k2: 0 lb/in^2
    k3: 0 lb/in^3
    damping: 1 lb s/in
    penetration_limit: 1 in
    edge_constant: 0.46
    saturation_force: 0 lb
    unloading_slope: 0 lb/in
    corners:
      - time: 0 s
        middle: [11 in, 11 in, 10 in]
        second: [22.1 in, 11 in, 39.9 in]
        third: [1.7 in, 11 in, 13.8 in]

# E-I cards: initial positions, angles (yaw, pitch, roll) and their rates. frame: vehicle (T
# field 5): the occupant's values are relative to the vehicle, which moves at 536.1 in/s (30.5 mph).
initial:
  torso:
    position: [19.4 in, 0 in, 18 in]
    velocity: [0 in/s, 0 in/s, 0 in/s]
    angles: [0 deg, 20 deg, 0 deg]
    rates: [0 deg/s, 0 deg/s, 0 deg/s]
  head:
    angles: [0 deg, -15 deg, 0 deg]
    rates: [0 deg/s, 0 deg/s, 0 deg/s]
  legs:
    angles: [0 deg, 7 deg, 0 deg]
    rates: [0 deg/s, 0 deg/s, 0 deg/s]
  vehicle:
    position: [0 in, 0 in, 0 in]
    velocity: [536.1 in/s, 0 in/s, 0 in/s]
    angles: [0 deg, 0 deg, 0 deg]
    rates: [0 deg/s, 0 deg/s, 0 deg/s]
  frame: vehicle

# K and Y cards: the contacts and ellipsoids the injury data reads, and the probabilities of the
# three events of the report's injury page.
injury:
  designations:
    seat_back: back_seat
    seat_cushion: seat_cushion
    chest: chest
    knee: knee
    forward_structure: [left_back_edge]
  events:
    - probability: 0.39
      name: "FRONT COLLISION"
    - probability: 0.292
      name: "RIGHT FRONT PASSENGER"
    - probability: 0.046
      name: "SHOULDER & LAP BELT USE"

# L and M cards: the four belt segments, anchored in the vehicle and attached to the torso, each
# with its saturation (Fmax, then unloading at slope D), load-deflection law and slack.
belts:
  left_shoulder:
    anchor: [0 in, -9.5 in, 0 in]
    attachment: [0 in, -2.5 in, -11 in]
    saturation_force: 1400 lb
    unloading_slope: 350 lb/in
    k1: 350 lb/in
    k2: 0 lb/in^2
    k3: 0 lb/in^3
    damping: 1 lb s/in
    slack: 0.5 in
    unused: false
    injury_tolerance: 0 lb
  right_shoulder:
    anchor: [14.5 in, 11 in, 36 in]
    attachment: [0 in, 5.3 in, 1.7 in]
    saturation_force: 500 lb
    unloading_slope: 350 lb/in
    k1: 350 lb/in
    k2: 0 lb/in^2
    k3: 0 lb/in^3
    damping: 1 lb s/in
    slack: 0.5 in
    unused: false
    injury_tolerance: 0 lb
  left_lap:
    anchor: [14.5 in, -11 in, 36 in]
    attachment: [0 in, -7.1 in, 7.2 in]
    saturation_force: 1500 lb
    unloading_slope: 312.5 lb/in
    k1: 312.5 lb/in
    k2: 0 lb/in^2
    k3: 0 lb/in^3
    damping: 1 lb s/in
    slack: 0 in
    unused: false
    injury_tolerance: 0 lb
  right_lap:
    anchor: [14.5 in, 11 in, 36 in]
    attachment: [0 in, 7.1 in, 7.2 in]
    k1: 312.5 lb/in
    k2: 0 lb/in^2
    k3: 0 lb/in^3
    damping: 1 lb s/in
    slack: 0 in
    unused: false
    injury_tolerance: 0 lb
# N and U cards: the vehicle's six acceleration pulses (x, y, z in g; yaw, pitch, roll in
# deg/s^2), piecewise linear, and their multipliers: only the x pulse acts (a frontal crash).
vehicle:
  pulses:
    x:
      multiplier: 1
      points:
        - [0 s, 0 g]
        - [0.0025 s, -30.021 g]
        - [0.005 s, -10 g]
        - [0.01 s, -40.114 g]
        - [0.015 s, -10 g]
        - [0.02 s, 0 g]
        - [0.025 s, -12.94 g]
        - [0.07 s, -14.959 g]
        - [0.09 s, -22.981 g]
        - [0.1 s, 0 g]
        - [0.5 s, 0 g]
    y:
      multiplier: 0
      points:
        - [0 s, 0 g]
        - [0.5 s, 0 g]
    z:
      multiplier: 0
      points:
        - [0 s, 0 g]
        - [2 s, 0 g]
    yaw:
      multiplier: 0
      points:
        - [0 s, 0 deg/s^2]
        - [2 s, 0 deg/s^2]
    pitch:
      multiplier: 0
      points:
        - [0 s, 0 deg/s^2]
        - [2 s, 0 deg/s^2]
    roll:
      multiplier: 0
      points:
        - [0 s, 0 deg/s^2]
        - [2 s, 0 deg/s^2]

# R, T and P cards: printing every 5 ms, the input listed, kinetic energies printed, and the
# debug control words (all switches off).
output:
  debug:
    words:
      - time: 0 s
        word: "00000000"
      - time: 2 s
        word: "00000000"
  print_step: 0.005 s
  recording: none
  list_input: true
  summary_inhibition: 0
  energy: true

# R and S cards: Milne-Hamming predictor-corrector started by the modified Runge-Kutta method,
# steps of at most 0.5 ms, halved at most 10 times (report 4.4).
integration:
  max_step: 0.0005 s
  starter: modified_runge_kutta
  predictor_corrector: milne_hamming
  acceleration_minimum: 1e-07
  velocity_change_limit: 1
  extrapolation_change_limit: 5
  velocity_convergence: 0.005
  time_epsilon: 1e-06 s
  max_subdivisions: 10
  execution_time_limit: 10 min
  weights: [1, 1, 1, 100, 100, 100, 100, 100, 100, 100, 100, 100]

# T card: the length of the run and gravity.
run:
  duration: 0.2 s
  gravity: 32.2 ft/s^2
