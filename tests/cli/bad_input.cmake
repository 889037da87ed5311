# Bad input to the uwx executable: each case must exit 2, say what is wrong (key path and line)
# on stderr, and write nothing (no output folder made, an earlier run's files byte-identical).
#
#   cmake -DUWX=path/to/uwx -DWORK=scratch/dir [-DCASE=name] -P bad_input.cmake
#
# Without CASE every case runs. tests/CMakeLists.txt includes this file with
# UWX_BAD_INPUT_LIST_ONLY set to learn the case names, and registers one CTest entry per case,
# cli.bad_input.<name>.
#
# Each case runs in its own folder WORK/<name>, which holds case.yaml (the base case below with
# the case's edits applied); uwx runs there as `uwx case.yaml -o out ARGS...` (or `uwx CMDLINE...`),
# so messages read "case.yaml:<line>: <key path>: ...". Edits are literal text replacements and
# must each match the base once; keep [ ] balanced inside each argument (CMake list rule).

cmake_policy(VERSION 3.25)  # script mode starts with old policies (empty list elements kept)

# The base case, valid (the case "valid_base" checks that). Line numbers, for the EXPECTs:
#  1 case      2 dimension   3 domain     4 lo     5 hi     6 particles   7 spacing   8 kernel
#  9 materials 10 water     11 density   12 sound_speed    13 fill       14 - {material...}
# 15 physics   16 gravity   17 time      18 end    19 cfl   20 output     21 interval
set(UWX_BAD_INPUT_BASE [=[case: tiny
dimension: 2
domain:
  lo: [0.0, 0.0]
  hi: [1.0, 1.0]
particles:
  spacing: 0.05
  kernel: gaussian
materials:
  water:
    density: 1000
    sound_speed: 20
fill:
  - {material: water, lo: [0.0, 0.0], hi: [0.5, 0.5]}
physics:
  gravity: [0.0, -9.81]
time:
  end: 0.01
  cfl: 0.25
output:
  interval: 0.005
]=])

set(UWX_BAD_INPUT_CASES "")
string(ASCII 255 UWX_BYTE_FF)  # bytes that are not UTF-8, for the cases that need them
string(ASCII 192 UWX_BYTE_C0)
set(UWX_BAD_INPUT_FAILED "")

# uwx_bad_input(NAME [EDIT from to]... [YAML text] [GROW size] [ARGS a...] [CMDLINE a...] [PRE_RUN]
#               [EXIT code] [EXPECT substring]...)
#   EDIT     replace `from` by `to` in the base case (each must occur exactly once)
#   YAML     case.yaml holds this text instead of the base case
#   ARGS     extra arguments after `case.yaml -o out`
#   CMDLINE  the whole argument list instead of `case.yaml -o out ARGS`
#   GROW     extend case.yaml to this size with zero bytes (`truncate -s`, e.g. 100M)
#   PRE_RUN  first run the base case into out/ (an earlier run that must stay untouched)
#   EXIT     the expected exit code (default 2)
#   EXPECT   substrings that stderr must contain (stdout where EXIT is 0)
function(uwx_bad_input name)
  list(APPEND UWX_BAD_INPUT_CASES ${name})
  set(UWX_BAD_INPUT_CASES "${UWX_BAD_INPUT_CASES}" PARENT_SCOPE)
  if(UWX_BAD_INPUT_LIST_ONLY OR (DEFINED CASE AND NOT CASE STREQUAL "" AND NOT CASE STREQUAL name))
    return()
  endif()
  cmake_parse_arguments(PARSE_ARGV 1 A "PRE_RUN" "YAML;EXIT;GROW" "EDIT;ARGS;CMDLINE;EXPECT")
  if(NOT DEFINED A_EXIT)
    set(A_EXIT 2)
  endif()
  set(errors "")

  # The case file.
  if(DEFINED A_YAML)
    set(yaml "${A_YAML}")
  else()
    set(yaml "${UWX_BAD_INPUT_BASE}")
  endif()
  list(LENGTH A_EDIT n_edit)
  math(EXPR odd "${n_edit} % 2")
  if(odd)
    message(FATAL_ERROR "bad_input case ${name}: EDIT takes pairs (from to)")
  endif()
  set(k 0)
  while(k LESS n_edit)
    math(EXPR k1 "${k} + 1")
    list(GET A_EDIT ${k} from)
    list(GET A_EDIT ${k1} to)
    string(FIND "${yaml}" "${from}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "bad_input case ${name}: the base case has no \"${from}\" to edit")
    endif()
    string(REPLACE "${from}" "${to}" yaml "${yaml}")
    math(EXPR k "${k} + 2")
  endwhile()

  set(dir "${WORK}/${name}")
  file(REMOVE_RECURSE "${dir}")
  file(MAKE_DIRECTORY "${dir}")
  file(WRITE "${dir}/case.yaml" "${yaml}")
  if(DEFINED A_GROW)
    execute_process(COMMAND truncate -s "${A_GROW}" "${dir}/case.yaml" RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "bad_input case ${name}: truncate -s ${A_GROW} failed")
    endif()
  endif()

  if(A_PRE_RUN)
    file(WRITE "${dir}/base.yaml" "${UWX_BAD_INPUT_BASE}")
    execute_process(COMMAND "${UWX}" base.yaml -o out --quiet WORKING_DIRECTORY "${dir}"
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0 OR NOT EXISTS "${dir}/out/config.resolved.yaml")
      message(FATAL_ERROR "bad_input case ${name}: the earlier run failed (exit ${rc}):\n${out}${err}")
    endif()
  endif()

  uwx_bad_input_snapshot("${dir}" before)

  if(DEFINED A_CMDLINE)
    set(cmd "${A_CMDLINE}")
  else()
    set(cmd case.yaml -o out ${A_ARGS})
  endif()
  execute_process(COMMAND "${UWX}" ${cmd} WORKING_DIRECTORY "${dir}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)

  if(NOT rc STREQUAL A_EXIT)
    string(APPEND errors "  exit code ${rc}, expected ${A_EXIT}\n")
  endif()
  # What was wrong goes to stderr; a success's report to stdout.
  if(A_EXIT EQUAL 0)
    set(stream stdout)
    set(text "${out}")
  else()
    set(stream stderr)
    set(text "${err}")
  endif()
  foreach(want IN LISTS A_EXPECT)
    string(FIND "${text}" "${want}" at)
    if(at EQUAL -1)
      string(APPEND errors "  ${stream} lacks \"${want}\"\n")
    endif()
  endforeach()
  uwx_bad_input_snapshot("${dir}" after)
  if(NOT before STREQUAL after)
    string(APPEND errors "  the case folder changed (something was written):\n"
                         "    before: ${before}\n    after:  ${after}\n")
  endif()

  string(JOIN " " shown ${cmd})
  if(errors)
    message("FAIL bad_input.${name}: uwx ${shown} (in ${dir})\n${errors}"
            "  stdout: ${out}\n  stderr: ${err}")
    list(APPEND UWX_BAD_INPUT_FAILED ${name})
    set(UWX_BAD_INPUT_FAILED "${UWX_BAD_INPUT_FAILED}" PARENT_SCOPE)
  else()
    string(STRIP "${text}" first)
    string(REGEX REPLACE "\n.*" "" first "${first}")
    message("ok   bad_input.${name}: ${first}")
  endif()
endfunction()

# Every file and folder under dir, with a SHA-256 of each file's bytes.
function(uwx_bad_input_snapshot dir var)
  file(GLOB_RECURSE entries LIST_DIRECTORIES true RELATIVE "${dir}" "${dir}/*")
  list(SORT entries)
  set(snap "")
  foreach(e IN LISTS entries)
    if(IS_DIRECTORY "${dir}/${e}")
      string(APPEND snap "${e}/ ")
    else()
      file(SHA256 "${dir}/${e}" sum)
      string(SUBSTRING "${sum}" 0 12 sum)
      string(APPEND snap "${e}=${sum} ")
    endif()
  endforeach()
  set(${var} "${snap}" PARENT_SCOPE)
endfunction()

if(NOT UWX_BAD_INPUT_LIST_ONLY)
  if(NOT UWX OR NOT WORK)
    message(FATAL_ERROR "usage: cmake -DUWX=path/to/uwx -DWORK=dir [-DCASE=name] -P bad_input.cmake")
  endif()
endif()

# --- the cases -------------------------------------------------------------------------------

# Control: the base case itself is valid, and --check writes nothing.
uwx_bad_input(valid_base ARGS --check EXIT 0 EXPECT "particles: 100")

# Keys.
uwx_bad_input(unknown_top_level_key
  EDIT "dimension: 2\n" "dimension: 2\ncolour: blue\n"
  EXPECT "case.yaml:3: colour: unknown key" "known keys here: case, dimension")
uwx_bad_input(unknown_nested_key
  EDIT "    sound_speed: 20\n" "    sound_speed: 20\n    colour: blue\n"
  EXPECT "case.yaml:13: materials.water.colour: unknown key" "known keys here: density, sound_speed")
uwx_bad_input(misspelt_required_key
  EDIT "    density: 1000" "    densty: 1000"
  EXPECT "case.yaml:11: materials.water.density: missing required key"
         "(is \"densty\" at line 11 a misspelling?)")
uwx_bad_input(missing_required_key
  EDIT "  end: 0.01\n" ""
  EXPECT "case.yaml:18: time.end: missing required key")
uwx_bad_input(duplicate_key
  EDIT "    sound_speed: 20\n" "    sound_speed: 20\n    density: 5\n"
  EXPECT "case.yaml:13: materials.water.density: duplicate key (first given at line 11)")

uwx_bad_input(shock_eos_in_bubble_stage
  EDIT "    sound_speed: 20\n" "    eos: jwl\n"
  EXPECT "case.yaml:12: materials.water.eos: eos: jwl is a shock-stage equation of state (set stage: shock)")
uwx_bad_input(detonation_in_bubble_stage
  EDIT "time:\n" "detonation: {mode: programmed}\ntime:\n"
  EXPECT "case.yaml:17: detonation: only the shock stage has a detonation (set stage: shock)")
uwx_bad_input(unknown_stage
  EDIT "dimension: 2\n" "dimension: 2\nstage: shok\n"
  EXPECT "case.yaml:3: stage: expected one of bubble, shock, got \"shok\"")

# Values.
uwx_bad_input(not_a_number
  EDIT "density: 1000" "density: abc"
  EXPECT "case.yaml:11: materials.water.density: expected a positive number in kg/m^3, got \"abc\"")
uwx_bad_input(unit_suffix
  EDIT "density: 1000" "density: 1000 kg/m^3"
  EXPECT "case.yaml:11: materials.water.density: expected a positive number in kg/m^3, got \"1000 kg/m^3\""
         "plain numbers in SI units")
uwx_bad_input(negative_spacing
  EDIT "spacing: 0.05" "spacing: -0.05"
  EXPECT "case.yaml:7: particles.spacing: expected a positive number in m, got -0.05")
uwx_bad_input(cfl_out_of_range
  EDIT "cfl: 0.25" "cfl: 5"
  EXPECT "case.yaml:19: time.cfl: expected a number in range (0, 2], got 5")
uwx_bad_input(position_verlet_with_continuity_density
  EDIT "cfl: 0.25" "cfl: 0.25\n  scheme: position_verlet"
  EXPECT "case.yaml:20: time.scheme: position_verlet needs stage: bubble and physics.density: summation")
uwx_bad_input(stop_at_rebound_without_gas
  EDIT "cfl: 0.25" "cfl: 0.25\n  stop_at: rebound"
  EXPECT "case.yaml:20: time.stop_at: rebound follows the gas volume of bubble.csv")
uwx_bad_input(bubble_symmetry_unknown_face
  EDIT "  interval: 0.005" "  interval: 0.005\n  bubble_symmetry: [x_lo, w_hi]"
  EXPECT "case.yaml:22: output.bubble_symmetry: expected a list of domain faces" "got 'w_hi'")
uwx_bad_input(bubble_symmetry_open_face
  EDIT "  interval: 0.005" "  interval: 0.005\n  bubble_symmetry: [y_hi]"
  EDIT "  lo: [0.0, 0.0]\n" "  lo: [0.0, 0.0]\n  walls: {y_hi: none}\n"
  EXPECT "output.bubble_symmetry: y_hi is open (walls: none)")
uwx_bad_input(bubble_material_unknown
  EDIT "  interval: 0.005" "  interval: 0.005\n  bubble_material: air"
  EXPECT "case.yaml:22: output.bubble_material: no material named \"air\"")
uwx_bad_input(bubble_material_not_gas
  EDIT "  interval: 0.005" "  interval: 0.005\n  bubble_material: water"
  EXPECT "case.yaml:22: output.bubble_material: material \"water\" is not phase: gas")
uwx_bad_input(jet_without_gas
  EDIT "  interval: 0.005" "  interval: 0.005\n  jet: true"
  EXPECT "case.yaml:22: output.jet: jet.csv follows the gas: the case has none")
uwx_bad_input(jet_without_axis
  EDIT "    sound_speed: 20" "    sound_speed: 20\n  gas: {phase: gas, density: 10, eos: polytropic, pressure: 5000}"
  EDIT "hi: [0.5, 0.5]}" "hi: [0.5, 0.5]}\n  - {material: gas, shape: circle, centre: [0.25, 0.25], radius: 0.1}"
  EDIT "  gravity: [0.0, -9.81]" "  gravity: [0.0, -9.81]\n  density: summation"
  EDIT "  interval: 0.005" "  interval: 0.005\n  jet: true"
  EXPECT "output.jet: jet.csv is taken on the bubble's axis of symmetry"
         "it needs one plane (e.g. [x_lo] for an axis along y), got 0 face(s)")
uwx_bad_input(fill_site_on_mirror_wall
  EDIT "spacing: 0.05" "spacing: 0.08"
  EDIT "hi: [0.5, 0.5]}" "hi: [1.0, 0.5]}"
  EXPECT "case.yaml:14: fill[0].hi: puts its last particle along x 0 spacings from the mirror wall x_hi instead of 1/2 (the extent, 1 m, is 12.5 spacings of 0.08 m)")
uwx_bad_input(unknown_time_scheme
  EDIT "cfl: 0.25" "cfl: 0.25\n  scheme: euler"
  EXPECT "case.yaml:20: time.scheme:" "predictor_corrector" "position_verlet")
uwx_bad_input(wrong_list_length
  EDIT "  lo: [0.0, 0.0]\n" "  lo: [0.0, 0.0, 0.0]\n"
  EXPECT "case.yaml:4: domain.lo: expected a list of 2 numbers (one per dimension), got a list of 3")
uwx_bad_input(domain_hi_not_above_lo
  EDIT "hi: [1.0, 1.0]" "hi: [1.0, -1.0]"
  EXPECT "case.yaml:5: domain.hi: must exceed domain.lo along y")
uwx_bad_input(bad_choice
  EDIT "kernel: gaussian" "kernel: quintic"
  EXPECT "case.yaml:8: particles.kernel: expected one of gaussian, wendland_c2, cubic_spline, got \"quintic\"")
uwx_bad_input(dimension_4
  EDIT "dimension: 2" "dimension: 4"
  EXPECT "case.yaml:2: dimension: expected an integer in [1, 3], got 4")
uwx_bad_input(not_a_bool
  EDIT "  interval: 0.005\n" "  interval: 0.005\n  dam_front: maybe\n"
  EXPECT "case.yaml:22: output.dam_front: expected true or false, got \"maybe\"")

# Fill blocks.
uwx_bad_input(fill_outside_domain
  EDIT "hi: [0.5, 0.5]" "hi: [1.5, 0.5]"
  EXPECT "case.yaml:14: fill[0].hi: puts particles outside the domain along x")
uwx_bad_input(fill_thinner_than_spacing
  EDIT "hi: [0.5, 0.5]" "hi: [0.5, 0.02]"
  EXPECT "case.yaml:14: fill[0].hi: the block is thinner than one particle spacing (0.05 m) along y")
uwx_bad_input(fill_blocks_overlap
  EDIT "  - {material: water, lo: [0.0, 0.0], hi: [0.5, 0.5]}"
       "  - {material: water, lo: [0.0, 0.0], hi: [0.5, 0.5]}\n  - {material: water, lo: [0.25, 0.25], hi: [0.75, 0.75]}"
  EXPECT "case.yaml:15: fill[1]: overlaps fill[0] (line 14)")
uwx_bad_input(fill_undefined_material
  EDIT "material: water" "material: oil"
  EXPECT "case.yaml:14: fill[0].material: no material named \"oil\" under materials")
uwx_bad_input(fill_not_a_list
  EDIT "fill:\n  - {material: water, lo: [0.0, 0.0], hi: [0.5, 0.5]}" "fill: water"
  EXPECT "case.yaml:13: fill: expected a non-empty list, got \"water\"")

# Two phases: material phase and stiffness, circle/sphere fills, the interface keys.
uwx_bad_input(material_bad_phase
  EDIT "    sound_speed: 20" "    sound_speed: 20\n    phase: plasma"
  EXPECT "case.yaml:13: materials.water.phase: expected one of liquid, gas, got \"plasma\"")
uwx_bad_input(material_sound_speed_and_reference_pressure
  EDIT "    sound_speed: 20" "    sound_speed: 20\n    reference_pressure: 1000"
  EXPECT "case.yaml:13: materials.water.reference_pressure: give sound_speed or reference_pressure, not both")
uwx_bad_input(polytropic_exponent_zero
  EDIT "    sound_speed: 20\n" "    eos: polytropic\n    pressure: 1000\n    exponent: 0\n"
  EXPECT "case.yaml:14: materials.water.exponent: expected a number in range (0, 20], got 0")
uwx_bad_input(polytropic_without_pressure
  EDIT "    sound_speed: 20\n" "    eos: polytropic\n"
  EXPECT "materials.water.pressure: missing required key")
uwx_bad_input(polytropic_with_tait_key
  EDIT "    sound_speed: 20\n" "    eos: polytropic\n    pressure: 1000\n    gamma: 1.4\n"
  EXPECT "case.yaml:14: materials.water.gamma: unknown key")
uwx_bad_input(fill_circle_rayleigh_pressure
  EDIT "hi: [0.5, 0.5]}" "hi: [0.5, 0.5]}\n  - {material: water, shape: circle, centre: [0.2, 0.2], radius: 0.1, liquid_pressure: rayleigh}"
  EXPECT "case.yaml:15: fill[1].liquid_pressure: rayleigh is the field of a sphere (dimension 3)")
uwx_bad_input(fill_sphere_in_2d
  EDIT "hi: [0.5, 0.5]}" "hi: [0.5, 0.5]}\n  - {material: water, shape: sphere, centre: [0.2, 0.2], radius: 0.1}"
  EXPECT "case.yaml:15: fill[1].shape: sphere needs dimension 3 (use circle)")
uwx_bad_input(fill_circle_outside_the_blocks
  EDIT "hi: [0.5, 0.5]}" "hi: [0.5, 0.5]}\n  - {material: water, shape: circle, centre: [0.8, 0.8], radius: 0.1}"
  EXPECT "case.yaml:15: fill[1].centre: must lie in a block of an earlier fill entry")
uwx_bad_input(fill_circle_negative_radius
  EDIT "hi: [0.5, 0.5]}" "hi: [0.5, 0.5]}\n  - {material: water, shape: circle, centre: [0.2, 0.2], radius: -0.1}"
  EXPECT "case.yaml:15: fill[1].radius: expected a positive number in m, got -0.1")
uwx_bad_input(fill_circle_initial_pressure
  EDIT "hi: [0.5, 0.5]}" "hi: [0.5, 0.5]}\n  - {material: water, shape: circle, centre: [0.2, 0.2], radius: 0.1, initial_pressure: zero}"
  EXPECT "case.yaml:15: fill[1].initial_pressure: not for a circle")
uwx_bad_input(two_phases_with_continuity_density
  EDIT "fill:\n  - {material: water, lo: [0.0, 0.0], hi: [0.5, 0.5]}"
       "  air: {phase: gas, density: 1, sound_speed: 20}\nfill:\n  - {material: water, lo: [0.0, 0.0], hi: [0.5, 0.5]}\n  - {material: air, shape: circle, centre: [0.2, 0.2], radius: 0.1}"
  ARGS --set physics.density=continuity
  EXPECT "physics.density: a case with a liquid and a gas needs the summation density")
uwx_bad_input(surface_tension_one_phase ARGS --set physics.surface_tension=0.07
  EXPECT "physics.surface_tension: needs a liquid and a gas material")
uwx_bad_input(surface_tension_negative ARGS --set physics.surface_tension=-1
  EXPECT "--set physics.surface_tension: expected a non-negative number in N/m, got -1")
uwx_bad_input(interface_sharpness_out_of_range ARGS --set physics.interface_sharpness=2
  EXPECT "--set physics.interface_sharpness: expected a number in")

# The file itself.
uwx_bad_input(yaml_syntax_error
  EDIT "physics:\n" "physics\n"
  EXPECT "case.yaml:16: YAML syntax error")
uwx_bad_input(not_a_map_at_top YAML "- case: tiny\n- dimension: 2\n"
  EXPECT "case.yaml: expected a YAML map of case settings at the top")
uwx_bad_input(missing_case_file CMDLINE nope.yaml -o out
  EXPECT "nope.yaml: cannot open the case file: No such file or directory")
uwx_bad_input(case_file_is_a_folder CMDLINE . -o out
  EXPECT ".: is a folder, not a case file")

# --set.
uwx_bad_input(set_bad_value ARGS --set particles.spacing=abc
  EXPECT "--set particles.spacing: expected a positive number in m, got \"abc\"")
uwx_bad_input(set_unit_suffix ARGS --set "time.end=2 s"
  EXPECT "--set time.end: expected a positive number in s, got \"2 s\"" "SI units")
uwx_bad_input(set_out_of_range ARGS --set time.cfl=5
  EXPECT "--set time.cfl: expected a number in range (0, 2], got 5")
uwx_bad_input(set_unknown_key ARGS --set particles.spaceing=0.1
  EXPECT "--set particles.spaceing: unknown key" "known keys here: spacing, kernel")
uwx_bad_input(set_unknown_top_level_key ARGS --set colour.shade=1
  EXPECT "--set colour: unknown key")
uwx_bad_input(set_into_a_value ARGS --set dimension.x=1
  EXPECT "--set dimension.x: dimension is not a map")
uwx_bad_input(set_without_value ARGS --set particles.spacing
  EXPECT "--set particles.spacing: expected key.path=value")
uwx_bad_input(set_unparsable_value ARGS --set "time.end={1"
  EXPECT "--set time.end: cannot parse value")
uwx_bad_input(set_list_index_past_end ARGS --set "fill[3].hi=[0.4, 0.4]"
  EXPECT "--set fill[3].hi: index 3 is past the end of a list of 1")
uwx_bad_input(set_list_index_not_a_number ARGS --set fill.first.hi=1
  EXPECT "--set fill.first.hi: first is not a list index (0, 1, ...)")
uwx_bad_input(set_list_entry_unknown_key ARGS --set "fill[0].high=[0.4, 0.4]"
  EXPECT "--set fill[0].high: unknown key" "known keys here: material, lo, hi")
uwx_bad_input(set_list_entry_bad_value ARGS --set fill.0.hi=[0.4]
  EXPECT "--set fill[0].hi: expected")
uwx_bad_input(set_with_check ARGS --check --set materials.water.density=-1
  EXPECT "--set materials.water.density: expected a positive number in kg/m^3, got -1")

# The command line.
uwx_bad_input(unknown_option ARGS --frobnicate
  EXPECT "unknown option --frobnicate" "usage: uwx CASE.yaml" "uwx --help lists the options")
uwx_bad_input(option_without_value CMDLINE case.yaml -o
  EXPECT "--output: 1 required DIR missing" "usage: uwx CASE.yaml")
uwx_bad_input(option_with_empty_value CMDLINE case.yaml --output= out
  EXPECT "--output: needs a value after the =" "usage: uwx CASE.yaml")
uwx_bad_input(set_without_argument CMDLINE case.yaml --set
  EXPECT "--set: 1 required k=v missing")
uwx_bad_input(no_case_file CMDLINE --quiet
  EXPECT "no case file given" "usage: uwx CASE.yaml")
uwx_bad_input(two_case_files CMDLINE case.yaml case.yaml -o out
  EXPECT "more than one case file given (case.yaml, case.yaml)")
# Options before the case file, the --opt=value forms, and --set taking one argument only (the
# case file after it stays the case file).
uwx_bad_input(options_in_any_order EXIT 0
  CMDLINE --set particles.spacing=0.1 case.yaml --set=time.end=0.02 --output=out --check
  EXPECT "particles: 25")
uwx_bad_input(help CMDLINE --help EXIT 0
  EXPECT "usage: uwx CASE.yaml" "--restart FILE" "--overwrite")
uwx_bad_input(version CMDLINE --version EXIT 0
  EXPECT "uwx 0." " (git ")

# Hostile input (issue 21): nothing a case file says may write outside the output folder or hang
# the run.
uwx_bad_input(case_name_escapes EDIT "case: tiny" "case: ../escaped"
  EXPECT "case.yaml:1: case: the case name makes the output's file names" "got \"../escaped\"")
uwx_bad_input(case_name_folder ARGS --set case=sub/dir
  EXPECT "--set case: the case name makes the output's file names" "got \"sub/dir\"")
uwx_bad_input(case_name_hidden EDIT "case: tiny" "case: .tiny"
  EXPECT "case.yaml:1: case: the case name" "not starting with a dot")
uwx_bad_input(output_interval_too_small EDIT "interval: 0.005" "interval: 1.0e-300"
  EXPECT "case.yaml:21: output.interval: 1e-300 s would write more than 10^7 rows or files up to time.end = 0.01 s; at least 1e-09 s")
uwx_bad_input(diagnostics_interval_too_small ARGS --set output.diagnostics_interval=1e-20
  EXPECT "--set output.diagnostics_interval: 1e-20 s would write more than 10^7")
uwx_bad_input(number_beyond_double EDIT "density: 1000" "density: 1e400"
  EXPECT "case.yaml:11: materials.water.density: expected a positive number in kg/m^3, got \"1e400\" (beyond what a double holds")
uwx_bad_input(number_below_double EDIT "density: 1000" "density: 5e-324"
  EXPECT "got \"5e-324\" (beyond what a double holds: from about 2.2e-308 to 1.8e308 in size)")
# Memory: estimated from the case and refused before anything is allocated.
uwx_bad_input(memory_in_check ARGS --check EXIT 0
  EXPECT "memory: about " "MiB on this machine (100 particles x 0.5 KB + 40 MiB a rank, 1 of 1 ranks here)")
uwx_bad_input(memory_beyond_machine ARGS --set particles.spacing=3e-5
  EXPECT "the case would need about " "(277788889 particles at the start, ~0.5 KB each, on 1 rank), more than the "
         "available here (MemAvailable): coarsen particles.spacing")
uwx_bad_input(memory_beyond_max_memory ARGS --set particles.spacing=1e-3 --max-memory 100M
  EXPECT "the case would need about 174 MiB of memory on this machine (250000 particles" "more than the 100 MiB allowed by --max-memory")
uwx_bad_input(max_memory_not_a_size ARGS --max-memory lots
  EXPECT "--max-memory lots: expected a size such as 8G or 500M")
uwx_bad_input(second_yaml_document EDIT "  interval: 0.005\n" "  interval: 0.005\n---\ncase: other\n"
  EXPECT "case.yaml:23: a second YAML document (after a --- line): a case file is one document")

# Hostile files (issue 21): each refused at its line, before anything is allocated or written.
uwx_bad_input(empty_value EDIT "  spacing: 0.05" "  spacing:"
  EXPECT "case.yaml:7: particles.spacing: expected a positive number in m, got nothing (null)")
uwx_bad_input(domain_beyond_reason EDIT "hi: [1.0, 1.0]" "hi: [1.0e30, 1.0]"
  EXPECT "case.yaml:5: domain: the domain (1e+30 x 1 m) holds 4e+32 lattice sites at particles.spacing = 0.05 m (line 7), more than 2e9")
uwx_bad_input(domain_zero_size EDIT "hi: [1.0, 1.0]" "hi: [0.0, 1.0]"
  EXPECT "case.yaml:5: domain.hi: must exceed domain.lo along x")
uwx_bad_input(tab_indentation EDIT "  spacing: 0.05" "\tspacing: 0.05"
  EXPECT "case.yaml:7: particles.spacing: YAML syntax error: "
         "(the line is indented with a tab: YAML indents with spaces only)")
uwx_bad_input(tab_indentation_after_spaces EDIT "  kernel: gaussian" "\tkernel: gaussian"
  EXPECT "case.yaml:8: particles.kernel: YAML syntax error: illegal tab when looking for indentation")
# "Billion laughs": nine levels of nine aliases (9^9 strings if expanded); yaml-cpp shares the
# nodes, and the reader looks at the value's kind only.
uwx_bad_input(alias_bomb
  EDIT "case: tiny\n" "case: tiny\nlols:\n  a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n  b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]\n  c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]\n  d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]\n  e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]\n  f: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e]\n  g: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f]\n  h: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g]\n  i: &i [*h, *h, *h, *h, *h, *h, *h, *h, *h]\n"
  EDIT "density: 1000" "density: *i"
  EXPECT "case.yaml:21: materials.water.density: expected a positive number in kg/m^3, got a list")
uwx_bad_input(alias_bomb_unknown_key
  EDIT "case: tiny\n" "case: tiny\nlols:\n  a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n  b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]\n  c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]\n  d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]\n  e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]\n  f: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e]\n  g: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f]\n  h: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g]\n  i: &i [*h, *h, *h, *h, *h, *h, *h, *h, *h]\n"
  EXPECT "case.yaml:2: lols: unknown key")
uwx_bad_input(deep_nesting EDIT "  gravity: [0.0, -9.81]" "  gravity: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[0]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]"
  EXPECT "case.yaml:16: lists and maps nested more than 64 deep: not a case file")
uwx_bad_input(file_of_100_megabytes GROW 100M
  EXPECT "case.yaml: 104857600 bytes is not a case file (at most 16 MiB)")
uwx_bad_input(nul_bytes GROW 4K
  EXPECT "case.yaml:22: YAML syntax error: unknown escape character: \\x00")
uwx_bad_input(only_a_comment YAML "# nothing here yet\n"
  EXPECT "case.yaml: expected a YAML map of case settings at the top")
uwx_bad_input(not_a_number_nan EDIT "density: 1000" "density: .nan"
  EXPECT "case.yaml:11: materials.water.density: expected a positive number in kg/m^3, got \".nan\"")
uwx_bad_input(not_a_number_nan_plain EDIT "  end: 0.01" "  end: nan"
  EXPECT "case.yaml:18: time.end: expected a positive number in s, got \"nan\"")
uwx_bad_input(infinite_value EDIT "    sound_speed: 20" "    sound_speed: .inf"
  EXPECT "case.yaml:12: materials.water.sound_speed: expected a positive number in m/s, got \".inf\"")
uwx_bad_input(infinite_value_plain EDIT "  end: 0.01" "  end: inf"
  EXPECT "case.yaml:18: time.end: expected a positive number in s, got \"inf\"")
uwx_bad_input(list_for_a_number EDIT "density: 1000" "density: [1000, 998]"
  EXPECT "case.yaml:11: materials.water.density: expected a positive number in kg/m^3, got a list")
uwx_bad_input(map_for_a_number EDIT "  cfl: 0.25" "  cfl: {value: 0.25}"
  EXPECT "case.yaml:19: time.cfl: expected")
uwx_bad_input(length_with_unit EDIT "  spacing: 0.05" "  spacing: 0.02 m"
  EXPECT "case.yaml:7: particles.spacing: expected a positive number in m, got \"0.02 m\"" "without a unit suffix")
uwx_bad_input(number_for_a_list EDIT "  gravity: [0.0, -9.81]" "  gravity: -9.81"
  EXPECT "case.yaml:16: physics.gravity: expected a list of 2 numbers (one per dimension), got \"-9.81\"")
uwx_bad_input(fill_lo_above_hi EDIT "lo: [0.0, 0.0], hi: [0.5, 0.5]" "lo: [0.5, 0.0], hi: [0.0, 0.5]"
  EXPECT "case.yaml:14: fill[0]")
uwx_bad_input(non_utf8_value EDIT "    density: 1000" "    density: 10${UWX_BYTE_FF}00"
  EXPECT "case.yaml:11: materials.water.density: expected a positive number in kg/m^3, got \"10\\xFF00\" (it holds bytes that are not printable text)")
uwx_bad_input(non_utf8_key EDIT "    sound_speed: 20" "    sound_speed: 20\n    c${UWX_BYTE_C0}lour: 1"
  EXPECT "case.yaml:13: materials.water.c\\xC0lour: unknown key")
uwx_bad_input(dimension_fraction EDIT "dimension: 2" "dimension: 2.5"
  EXPECT "case.yaml:2: dimension: expected")
# Found by fuzzing the case reader (tests/fuzz): a material name that is not one key-path part
# (uncaught, exit 1, before), a stray comma (yaml-cpp 0.7 loops for ever on it, memory growing).
uwx_bad_input(material_name_with_dot EDIT "  water:" "  water.x:"
  EXPECT "case.yaml:10: materials: a material's name is one part of its keys' paths")
uwx_bad_input(stray_comma YAML ", case: tiny\n"
  EXPECT "case.yaml:1: YAML syntax error: unexpected ','")
uwx_bad_input(integer_beyond_long ARGS --set checkpoint.keep=1e30
  EXPECT "--set checkpoint.keep: expected an integer in")

# The output folder holds an earlier run: refused without --overwrite, its files untouched.
uwx_bad_input(checkpoint_every_without_unit EDIT "  interval: 0.005" "  interval: 0.005\ncheckpoint:\n  every: 100"
  EXPECT "case.yaml:23: checkpoint.every: the unit is missing" "\"<n> steps\"")
uwx_bad_input(checkpoint_every_unknown_unit ARGS --set "checkpoint.every=10 minutes"
  EXPECT "--set checkpoint.every: unknown unit \"minutes\"")
uwx_bad_input(checkpoint_every_fractional_steps ARGS --set "checkpoint.every=2.5 steps"
  EXPECT "checkpoint.every: the step count must be a whole number")
uwx_bad_input(gauge_outside_domain EDIT "  interval: 0.005" "  interval: 0.005\ngauges:\n  - {name: g1, x: [0.5, 1.5]}"
  EXPECT "case.yaml:23: gauges[0].x: is outside the domain along y")
uwx_bad_input(gauge_duplicate_name EDIT "  interval: 0.005" "  interval: 0.005\ngauges:\n  - {name: g1, x: [0.5, 0.5]}\n  - {name: g1, x: [0.2, 0.2]}"
  EXPECT "case.yaml:24: gauges[1].name: \"g1\" is already the name of the gauge on line 23")
uwx_bad_input(gauge_bad_name EDIT "  interval: 0.005" "  interval: 0.005\ngauges:\n  - {name: \"a,b\", x: [0.5, 0.5]}"
  EXPECT "gauges[0].name: \"a,b\" is not a column name")
uwx_bad_input(gauge_unknown_key EDIT "  interval: 0.005" "  interval: 0.005\ngauges:\n  - {name: g, x: [0.5, 0.5], field: pressure}"
  EXPECT "gauges[0].field")
uwx_bad_input(refinement_level_out_of_range EDIT "  interval: 0.005" "  interval: 0.005\nrefinement:\n  max_level: 9"
  EXPECT "case.yaml:23: refinement.max_level")
uwx_bad_input(refinement_region_deeper_than_max EDIT "  interval: 0.005" "  interval: 0.005\nrefinement:\n  max_level: 2\n  regions:\n    - {lo: [0.1, 0.1], hi: [0.4, 0.4], level: 3}"
  EXPECT "case.yaml:25: refinement.regions[0].level: is deeper than refinement.max_level (2)")
uwx_bad_input(refinement_region_outside_domain EDIT "  interval: 0.005" "  interval: 0.005\nrefinement:\n  regions:\n    - {lo: [0.1, 0.1], hi: [0.4, 1.4]}"
  EXPECT "case.yaml:24: refinement.regions[0].hi: is outside the domain along y")
uwx_bad_input(refinement_sphere_centre_outside EDIT "  interval: 0.005" "  interval: 0.005\nrefinement:\n  regions:\n    - {shape: circle, centre: [1.5, 0.5], radius: 0.2}"
  EXPECT "case.yaml:24: refinement.regions[0].centre: is outside the domain along x")
uwx_bad_input(refinement_interface_without_gas EDIT "  interval: 0.005" "  interval: 0.005\nrefinement:\n  interface: {width: 0.1}"
  EXPECT "case.yaml:23: refinement.interface: needs a gas and a liquid material in the fill")
# A water block with a bubble of air in it (lines 13, 16, 19 added): refinement from line 25.
uwx_bad_input(refinement_interface_deeper_than_max EDIT "    sound_speed: 20" "    sound_speed: 20\n  air: {phase: gas, density: 1, eos: polytropic, pressure: 1.0e5, exponent: 1.4}" EDIT "hi: [0.5, 0.5]}" "hi: [0.5, 0.5]}\n  - {material: air, shape: circle, centre: [0.25, 0.25], radius: 0.1}" EDIT "  gravity: [0.0, -9.81]" "  gravity: [0.0, -9.81]\n  density: summation" EDIT "  interval: 0.005" "  interval: 0.005\nrefinement:\n  max_level: 2\n  interface: {level: 3, width: 0.1}"
  EXPECT "case.yaml:27: refinement.interface.level: is deeper than refinement.max_level (2)")
uwx_bad_input(refinement_interface_width_not_positive EDIT "    sound_speed: 20" "    sound_speed: 20\n  air: {phase: gas, density: 1, eos: polytropic, pressure: 1.0e5, exponent: 1.4}" EDIT "hi: [0.5, 0.5]}" "hi: [0.5, 0.5]}\n  - {material: air, shape: circle, centre: [0.25, 0.25], radius: 0.1}" EDIT "  gravity: [0.0, -9.81]" "  gravity: [0.0, -9.81]\n  density: summation" EDIT "  interval: 0.005" "  interval: 0.005\nrefinement:\n  interface: {level: 2, width: -0.1}"
  EXPECT "case.yaml:26: refinement.interface.width: expected a positive number in m, got -0.1")
uwx_bad_input(refinement_interface_narrower_than_a_coarse_support EDIT "    sound_speed: 20" "    sound_speed: 20\n  air: {phase: gas, density: 1, eos: polytropic, pressure: 1.0e5, exponent: 1.4}" EDIT "hi: [0.5, 0.5]}" "hi: [0.5, 0.5]}\n  - {material: air, shape: circle, centre: [0.25, 0.25], radius: 0.1}" EDIT "  gravity: [0.0, -9.81]" "  gravity: [0.0, -9.81]\n  density: summation" EDIT "  interval: 0.005" "  interval: 0.005\nrefinement:\n  interface: {level: 2, width: 0.05}"
  EXPECT "case.yaml:26: refinement.interface.width: must be at least the kernel support of a level-1 particle, 0.09 m")
uwx_bad_input(refinement_interface_width_missing EDIT "    sound_speed: 20" "    sound_speed: 20\n  air: {phase: gas, density: 1, eos: polytropic, pressure: 1.0e5, exponent: 1.4}" EDIT "hi: [0.5, 0.5]}" "hi: [0.5, 0.5]}\n  - {material: air, shape: circle, centre: [0.25, 0.25], radius: 0.1}" EDIT "  gravity: [0.0, -9.81]" "  gravity: [0.0, -9.81]\n  density: summation" EDIT "  interval: 0.005" "  interval: 0.005\nrefinement:\n  interface: {level: 2}"
  EXPECT "case.yaml:26: refinement.interface.width: missing required key")
uwx_bad_input(refinement_interface_too_many_particles EDIT "    sound_speed: 20" "    sound_speed: 20\n  air: {phase: gas, density: 1, eos: polytropic, pressure: 1.0e5, exponent: 1.4}" EDIT "hi: [0.5, 0.5]}" "hi: [0.5, 0.5]}\n  - {material: air, shape: circle, centre: [0.25, 0.25], radius: 0.1}" EDIT "  gravity: [0.0, -9.81]" "  gravity: [0.0, -9.81]\n  density: summation" EDIT "  interval: 0.005" "  interval: 0.005\nrefinement:\n  max_level: 7\n  interface: {level: 7, width: 1000}"
  EXPECT "case.yaml:27: refinement.interface: gives more than 2e9 particles at its level")
uwx_bad_input(refinement_split_not_above_one EDIT "  interval: 0.005" "  interval: 0.005\nrefinement:\n  split: 0.8"
  EXPECT "case.yaml:23: refinement.split")
uwx_bad_input(refinement_merge_not_below_one EDIT "  interval: 0.005" "  interval: 0.005\nrefinement:\n  merge: 1.5"
  EXPECT "case.yaml:23: refinement.merge")
uwx_bad_input(refinement_merge_against_split EDIT "  interval: 0.005" "  interval: 0.005\nrefinement:\n  split: 1.5\n  merge: 0.45"
  EXPECT "refinement.merge: 2^D x refinement.merge (1.8) exceeds refinement.split (1.5)")
uwx_bad_input(refinement_in_the_shock_stage EDIT "dimension: 2" "dimension: 2\nstage: shock" EDIT "  interval: 0.005" "  interval: 0.005\nrefinement:\n  max_level: 2"
  EXPECT "refinement: is for the bubble stage")
uwx_bad_input(transition_in_the_bubble_stage EDIT "  interval: 0.005" "  interval: 0.005\ntransition:\n  depth: 3.5"
  EXPECT "case.yaml:23: transition: the transition criterion needs stage: shock and dimension: 3")
uwx_bad_input(geometry_needs_a_1d_shock_case EDIT "  hi: [1.0, 1.0]" "  hi: [1.0, 1.0]\n  geometry: spherical"
  EXPECT "case.yaml:6: domain.geometry: spherical needs dimension: 1 and stage: shock")
uwx_bad_input(geometry_unknown ARGS --set domain.geometry=conical
  EXPECT "--set domain.geometry: expected one of planar, cylindrical, spherical, got \"conical\"")
uwx_bad_input(h_floor_outside_the_shock_stage ARGS --set particles.h_floor=0.5
  EXPECT "--set particles.h_floor: applies to the shock stage's variable smoothing length only")
uwx_bad_input(decomposition_weights_unknown ARGS --set decomposition.weights=random
  EXPECT "--set decomposition.weights: expected one of neighbours, uniform, got \"random\"")
uwx_bad_input(momentum_reference_pressure_not_a_number ARGS --set physics.momentum_reference_pressure=abc
  EXPECT "--set physics.momentum_reference_pressure: expected a number in Pa, got \"abc\"")
uwx_bad_input(charge_gas_unknown EDIT "  interval: 0.005" "  interval: 0.005\ncharge:\n  mass: 0.055\n  centre: [0.5, 0.5]\n  gas: air"
  EXPECT "case.yaml:25: charge.gas: no material named \"air\"")
uwx_bad_input(charge_gas_not_a_gas EDIT "  interval: 0.005" "  interval: 0.005\ncharge:\n  mass: 0.055\n  centre: [0.5, 0.5]\n  gas: water"
  EXPECT "case.yaml:25: charge.gas: material \"water\" is not phase: gas")
uwx_bad_input(charge_centre_outside EDIT "  interval: 0.005" "  interval: 0.005\ncharge:\n  mass: 0.055\n  centre: [0.5, 1.5]\n  gas: water"
  EXPECT "case.yaml:24: charge.centre: is outside the domain along y")
uwx_bad_input(charge_depth_restated EDIT "    sound_speed: 20" "    sound_speed: 20\n  gas: {phase: gas, density: 10, eos: polytropic, pressure: 5000}"
  EDIT "  interval: 0.005" "  interval: 0.005\ncharge:\n  mass: 0.055\n  depth: 3.5\n  centre: [0.5, 0.5]\n  gas: gas"
  EXPECT "case.yaml:25: charge.depth: not a key of charge: the depth is the charge centre's distance below the top of the liquid block that holds it")
uwx_bad_input(charge_shock_shells_too_few EDIT "    sound_speed: 20" "    sound_speed: 20\n  gas: {phase: gas, density: 10, eos: polytropic, pressure: 5000}"
  EDIT "  interval: 0.005" "  interval: 0.005\ncharge:\n  mass: 0.055\n  centre: [0.5, 0.5]\n  gas: gas\n  shock: {shells: 2}"
  EXPECT "case.yaml:27: charge.shock.shells: expected an integer in [4, 1000000], got 2")
uwx_bad_input(charge_shock_too_many_shells EDIT "    sound_speed: 20" "    sound_speed: 20\n  gas: {phase: gas, density: 10, eos: polytropic, pressure: 5000}"
  EDIT "  interval: 0.005" "  interval: 0.005\ncharge:\n  mass: 0.055\n  centre: [0.5, 0.5]\n  gas: gas\n  shock: {shells: 1000000, radius: 1.0e6}"
  EXPECT "case.yaml:27: charge.shock.radius: gives more than 2e9 shells in the shock stage")
uwx_bad_input(charge_without_mass EDIT "  interval: 0.005" "  interval: 0.005\ncharge:\n  centre: [0.5, 0.5]\n  gas: water"
  EXPECT "case.yaml:23: charge.mass: missing required key")
uwx_bad_input(cavitation_pressure_above_the_background ARGS --set materials.water.cavitation_pressure=2339
  EXPECT "--set materials.water.cavitation_pressure: must be below the material's background_pressure (0 Pa)")
uwx_bad_input(cavitation_pressure_not_a_number ARGS --set materials.water.cavitation_pressure=vapour
  EXPECT "--set materials.water.cavitation_pressure: expected a number in Pa, got \"vapour\"")
uwx_bad_input(cavitation_default_of_an_explosion_above_the_background EDIT "    sound_speed: 20" "    sound_speed: 20\n  gas: {phase: gas, density: 10, eos: polytropic, pressure: 5000}"
  EDIT "  interval: 0.005" "  interval: 0.005\ncharge:\n  mass: 0.055\n  centre: [0.5, 0.5]\n  gas: gas"
  EXPECT "case.yaml:11: materials.water: the cavitation cut-off of an explosion case (cavitation_pressure, default 2339 Pa) is not below the material's background_pressure (0 Pa)")
uwx_bad_input(inner_pressure_unknown EDIT "hi: [0.5, 0.5]}" "hi: [0.5, 0.5]}\n  - {material: water, shape: circle, centre: [0.2, 0.2], radius: 0.1, inner_pressure: hydrostatic}"
  EXPECT "case.yaml:15: fill[1].inner_pressure: expected one of equilibrium, absolute, got \"hydrostatic\"")
uwx_bad_input(charge_bubble_start_gas_not_polytropic EDIT "    sound_speed: 20" "    sound_speed: 20\n  gas: {phase: gas, density: 10, sound_speed: 30, gamma: 1.25}"
  EDIT "  interval: 0.005" "  interval: 0.005\ncharge:\n  mass: 0.055\n  centre: [0.5, 0.5]\n  gas: gas\n  bubble_start: transition"
  EXPECT "case.yaml:27: charge.bubble_start: transition needs the gas material \"gas\" to be eos: polytropic")
uwx_bad_input(charge_bubble_start_in_2d EDIT "    sound_speed: 20" "    sound_speed: 20\n  gas: {phase: gas, density: 10, eos: polytropic, pressure: 5000}"
  EDIT "  interval: 0.005" "  interval: 0.005\ncharge:\n  mass: 0.055\n  centre: [0.5, 0.5]\n  gas: gas\n  bubble_start: transition"
  EXPECT "case.yaml:27: charge.bubble_start: transition maps the 1D spherical state onto a 3D bubble stage (dimension: 3)")
uwx_bad_input(charge_bubble_start_unresolved YAML [=[case: tiny3
dimension: 3
domain:
  lo: [0.0, 0.0, 0.0]
  hi: [1.0, 1.0, 1.0]
particles:
  spacing: 0.1
materials:
  water: {density: 1000, sound_speed: 20, background_pressure: 101325}
  gas: {phase: gas, density: 10, eos: polytropic, pressure: 5000}
fill:
  - {material: water, lo: [0.0, 0.0, 0.0], hi: [1.0, 1.0, 1.0]}
physics:
  density: summation
time:
  end: 0.01
output:
  interval: 0.005
charge:
  mass: 0.055
  centre: [0.5, 0.5, 0.5]
  gas: gas
  bubble_start: transition
]=]
  EXPECT "case.yaml:23: charge.bubble_start: transition needs the charge's region refined to a spacing of half the charge radius (0.010023 m) or finer"
  EXPECT "the spacing at charge.centre is 0.1 m (refinement.regions: a sphere about the centre, its level 4 or more)")
uwx_bad_input(earlier_run_without_overwrite PRE_RUN ARGS --set time.end=0.02
  EXPECT "output folder out holds an earlier run; pass --overwrite")

# ---------------------------------------------------------------------------------------------

if(NOT UWX_BAD_INPUT_LIST_ONLY)
  if(DEFINED CASE AND NOT CASE STREQUAL "" AND NOT CASE IN_LIST UWX_BAD_INPUT_CASES)
    message(FATAL_ERROR "bad_input: no case named ${CASE} (cases: ${UWX_BAD_INPUT_CASES})")
  endif()
  if(UWX_BAD_INPUT_FAILED)
    message(FATAL_ERROR "bad_input: failed: ${UWX_BAD_INPUT_FAILED}")
  endif()
endif()
