# A study of the report's sample run (examples/a045.yaml): how the seat cushion's stiffness, the
# shoulder belts' slack and the crash pulse's severity move the head and chest injury measures.
# 200 runs over a Latin hypercube (one run in each of 200 equal strata of every parameter).
# About a tenth of the runs stop on the integrator's fatal error of too many step halvings
# (Table 19); the study records them with their message and goes on. docs/studies.md says what
# every key means.
#
#   hsri3d study run examples/a045_study.yaml             # -> examples/a045_study.sqlite
#   hsri3d study report examples/a045_study.sqlite -o a045_study.html
#   hsri3d study export examples/a045_study.sqlite -o a045_study.csv
hsri3d_study: 1
name: a045 cushion, belt slack and pulse
base: a045.yaml
parameters:
  cushion_k1:                    # linear term of the seat cushion's load-deflection law
    path: contacts.seat_cushion.k1
    unit: lb/in
    range: [150, 350]            # the sample deck has 250
  belt_slack:                    # both shoulder belts, moved together
    paths: [belts.left_shoulder.slack, belts.right_shoulder.slack]
    unit: in
    range: [0, 1.5]              # the sample deck has 0.5
  pulse_scale:                   # every vehicle pulse times this factor
    pulse_scale: amplitude
    range: [0.8, 1.2]
design:
  type: latin_hypercube
  runs: 200
  seed: 1971
responses:
  hic15: {criterion: HIC15}
  head_peak: {criterion: HEAD PEAK}
  chest_clip: {criterion: CHEST 3 MS CLIP}
  severity_index: {severity_index: true}
  shoulder_belt_load: {criterion: SHOULDER BELT LOAD}
  head_forward: {channel: head_x_disp, of: max}
  head_forward_time: {channel: head_x_disp, of: peak_time}
