# The shaft-gear-pin product of the original cell (CELL_REFERENCE, "The product").
# Both sequences are here as routes of one alternative group; the optimiser, not this
# file, picks one. Durations are one work cycle each (search, preshape, grasp, transfer,
# place, release), built up from the device figures of CELL_REFERENCE:
#   - vision search: move to POS1 and grab a frame, 1.0 s;
#   - preshape: the fingers move ~30 mm at their top speed of 14.5 mm/s, 2.0 s;
#   - grasp: close until the tactile pads report contact, ~20 mm at 14.5 mm/s, 1.5 s;
#   - arm transfers (table -> mid-point -> fixture): 1.0-1.5 s each at the IRB 140's axis
#     speeds (200-450 deg/s, about half reached on short moves);
#   - fixture: a full jaw travel takes 2.5 s, a grasp 0.5 s;
#   - release 1.0 s (motors off and open), retract 0.5 s.
# Travel between operations is derived from plans/cell_layout.yaml (costs.travel).
name: shaft_gear_pin
description: Shaft with base and cross-hole, small gear with a step, big gear, pin.

parts:
  - name: shaft
    shape: cylinder
    dimensions:
      length: 120.0              # overall, base included
      diameter: 16.0
      base_diameter: 40.0
      base_height: 20.0
      cross_hole_diameter: 5.0
      cross_hole_from_top: 10.0  # hole axis perpendicular to the shaft axis
      tip_chamfer: 1.0           # 45 deg lead-in on the tip: a bore lands within it
      cross_hole_chamfer: 0.5    # 45 deg countersink on both openings of the cross-hole
    mass_kg: 0.35
    features: [base, cross_hole]
    orientations: [lying, standing]
  - name: small_gear
    shape: disk
    dimensions:
      diameter: 45.0
      thickness: 10.0
      step_diameter: 28.0        # raised hub on one face
      step_height: 5.0
      bore_diameter: 16.5
      bore_chamfer: 0.5          # 45 deg on both bore edges
    mass_kg: 0.12
    features: [step, bore]
    orientations: [step_up, step_down]
  - name: big_gear
    shape: disk
    dimensions:
      diameter: 62.0
      thickness: 10.0
      bore_diameter: 16.5
      bore_chamfer: 0.5          # 45 deg on both bore edges
    mass_kg: 0.22
    features: [bore]
    orientations: [flat]
  - name: pin
    shape: pin
    dimensions:
      length: 30.0
      diameter: 4.5
    mass_kg: 0.004
    features: []
    orientations: [in_holder]    # picked from the pin holder by a taught motion, not by vision

operations:
  # The direct sequence (route direct).
  - id: fix_shaft
    kind: fix
    part: shaft
    finger_config: 1
    place: fixture
    # search 1.0 + to part 1.0 + preshape 2.0 + grasp 1.5 + to fixture 1.5
    # + jaws close 2.5 + clamp 0.5 + release 1.0 + retract 0.5
    duration_s: 11.5
    complexity: 1.0
    description: Fix the shaft's base in the fixture.
  - id: mount_small_gear
    kind: mount
    part: small_gear
    orientation: step_down       # plain side up: the step goes toward the shaft's base
    finger_config: 2
    place: fixture
    # search 1.0 + to part 1.0 + preshape 2.0 + grasp 1.5 + to fixture 1.5
    # + slide 50 mm down the shaft at 50 mm/s 1.0 + release 1.0 + retract 0.5
    duration_s: 9.5
    complexity: 1.0
    description: Mount the small gear on the shaft, step side toward the shaft's base.
  # The alternative sequence (route small_gear_first).
  - id: fix_small_gear
    kind: fix
    part: small_gear
    orientation: step_up
    finger_config: 2
    place: fixture
    duration_s: 11.5             # as fix_shaft
    complexity: 1.0
    description: Fix the small gear, step side up.
  - id: insert_shaft
    kind: insert
    part: shaft
    finger_config: 1
    place: fixture
    # as a mount, + wrist turns the shaft base-up (180 deg at 360 deg/s) 0.5,
    # and a slower insertion through the bore 1.5 instead of 1.0
    duration_s: 10.0
    complexity: 2.0              # inserting upside down into a clamped gear, no guide
    description: Insert the shaft into the small gear with its base above.
  - id: refix_subassembly
    kind: refix
    part: shaft
    finger_config: 1
    place: fixture
    # grasp the shaft 1.5 + jaws open 2.5 + lift 1.0 + turn over 0.5 + present 1.0
    # + jaws close 2.5 + clamp 0.5 + release 1.0 + retract 0.5
    duration_s: 11.0
    complexity: 3.0              # regrasping a loose two-part subassembly
    description: Turn the shaft and gear upside down and fix them again.
  # Both sequences end the same way.
  - id: mount_big_gear
    kind: mount
    part: big_gear
    orientation: flat
    finger_config: 2
    place: fixture
    duration_s: 9.5              # as mount_small_gear
    complexity: 1.0
    description: Mount the big gear.
  - id: insert_pin
    kind: insert
    part: pin
    finger_config: 3
    place: fixture
    # taught pick at the pin holder 1.5 + grasp 1.0 + to fixture 1.5
    # + insert through the 5 mm cross-hole, slowly 2.0 + release 1.0 + retract 0.5
    duration_s: 7.5
    complexity: 2.0              # 4.5 mm pin into a 5 mm hole
    description: Install the pin through the shaft's cross-hole.
  - id: remove_assembly
    kind: remove
    part: shaft
    finger_config: 1
    place: output
    # grasp the shaft 1.5 + jaws open 2.5 + lift 1.0 + place at the output 1.0 + release 1.0
    duration_s: 7.0
    complexity: 1.0
    description: Take the finished assembly out of the fixture and put it at the output.

precedence:
  - [fix_shaft, mount_small_gear, mount_big_gear]
  - [fix_small_gear, insert_shaft, refix_subassembly, mount_big_gear]
  - [mount_big_gear, insert_pin, remove_assembly]

alternatives:
  - group: first_parts
    description: Which part goes into the fixture first.
    routes:
      direct: [fix_shaft, mount_small_gear]
      small_gear_first: [fix_small_gear, insert_shaft, refix_subassembly]

costs:
  # Rotating the two moving fingers about the palm and moving them to the new pregrasp:
  # ~70 mm of finger travel at 14.5 mm/s.
  finger_change_s: 5.0
  kind_extra_s:
    # Re-fixing moves the jaws through their full 50 mm run once more (2.5 s) to re-centre
    # the subassembly, on top of the refix operation itself.
    refix: 2.5
  # One unit of complexity is a 10 % chance of redoing a ~10 s work cycle: 1 s expected.
  complexity_s_per_unit: 1.0
  travel:
    derive_from_layout: true
    axis_speed_fraction: 0.5     # short moves with accelerations and zones: half top speed
    move_overhead_s: 0.3         # the vertical approach through the safe height

start:
  place: home
