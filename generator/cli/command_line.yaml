# The command line: every command with its description and its options, in
# the order `kinsynth COMMAND --help` lists them. It is compiled into the
# tool; the code of a command binds each option named here to one of its
# fields (cli/command_builder.hpp), and an option named here but not bound,
# or bound but not named here, stops the tool at start-up.
#
# An option: `name` (a positional argument has no leading dash), `help`,
# and optionally `required: true`, `integers: [lowest, highest]` (digits
# only, both bounds stated in the message; `max_configurations` stands for
# that limit of the tool), `non_negative_integer: true` (0 to 2^64 - 1), or
# `choices: [...]`. `use: GROUP` puts a group's options in that place; an
# option listed again after it keeps its place and takes the new help.
# `{max_configurations}` in a help text is replaced by the limit.

groups:
  model:
    - name: MODEL
      required: true
      help: model file (.kin, .urdf or .yaml) or built-in robot name
    - name: --base
      help: "URDF: the chain's first link, of MODEL or of the --urdf original (default: the root link)"
    - name: --tip
      help: "URDF MODEL: the chain's last link, whose frame is the end frame (default: the only leaf link)"

  rig:
    - name: --measure
      help: "what the rig measures: pose, position, relative-pose or relative-position (default pose)"
    - name: --tool-point
      help: "the measured point x,y,z in the end frame, metres unless a unit is given (default: the model's)"
    - name: --samples
      integers: [0, max_configurations]
      help: number m of random configurations, at most {max_configurations} (default max(200, 10 x columns))
    - name: --seed
      non_negative_integer: true
      help: seed of the random configurations, a non-negative integer (default 1)

  synthesis:
    - name: --method
      help: >-
        rules (parallel/perpendicular axes; where they do not apply, columns takes over and the report says
        why) or columns (any axes); default rules, or columns with --strategy
    - name: --strategy
      help: >-
        columns method: letters J B T L R applied in turn, optionally after Base (default L); see
        docs/synthesis.md

  measurement-file:
    - name: --data
      required: true
      help: measurement file (docs/estimation.md)
    - name: --measure
      help: "position, pose (default: what the file holds), or relative-position / relative-pose"

  data-format:
    - name: --units
      help: >-
        units of the measurement file's values written without one, e.g. 'mm deg' (the same as a '# units:
        mm deg' line in the file, which must agree; default metres and radians)
    - name: --columns
      help: >-
        the file's column names mapped to what they hold, NAME=ROLE,...: a joint variable, x, y, z, rx, ry,
        rz, qw, qx, qy, qz, weight, sigma_p, sigma_r, or ignore (e.g. 'X=x,Y=y,Z=z,point=ignore')
    - name: --inverse-poses
      help: >-
        pose data: every row is the measuring frame's pose in the end frame, as a camera on the flange
        reports the fixed target it sees; read inverted (use --measure relative-pose: the target is the
        measuring frame, the camera the tool)

  sigma:
    - name: --position-sigma
      help: >-
        the measuring system's position uncertainty, one value or x,y,z (e.g. 0.02mm or 0.01,0.01,0.03mm):
        coordinates are weighted by 1/sigma
    - name: --orientation-sigma
      help: >-
        pose data: the orientation uncertainty, one value or about x,y,z (e.g. 0.01deg); weighs orientation
        against position residuals (needs --position-sigma)

  loss:
    - name: --loss
      help: >-
        squared (plain least squares, the default), or a robust loss that discounts outlying measurements:
        huber, cauchy or soft-l1 (docs/estimation.md)
    - name: --loss-scale
      help: >-
        the robust loss's scale, a residual length such as 0.1mm (default: estimated from the plain
        least-squares residuals, stated in the report)

  json:
    - name: --json
      help: print the result as one JSON object (schemas in docs/)

  report:
    - name: --report
      help: also write an HTML report with plots and its JSON into this directory

  force:
    - name: --force
      help: replace existing output files

commands:
  - name: demo
    about: Run the main job on the built-in PUMA-560

  - name: show
    about: >-
      Print a model in the paper's notation with its joints and parameters by role; the output is a model
      file
    options:
      - use: model
      - name: --out
        help: write the model file to this file instead of standard output
      - use: force

  - name: fk
    about: "Forward kinematics: the end pose at given joint values"
    options:
      - use: model
      - name: --q
        required: true
        help: >-
          joint values, comma- or blank-separated; radians and metres unless a unit is given (e.g. "0, 30deg,
          -45deg, 0, 10deg, 0")
      - name: --set
        help: override a parameter value, NAME=VALUE (repeatable)
      - name: --tool-point
        help: >-
          also the position of this point x,y,z of the end frame, metres unless a unit is given (default: the
          model's tool point; a URDF has none)
      - use: json

  - name: complete
    about: >-
      Print the complete redundant model (paper eq. 5): a block [Tx Ty Tz Rx Ry Rz] at the base and after
      every joint plus a joint offset per joint, carrying the nominal geometry; the output is a model file
    options:
      - use: model
      - name: --out
        help: write the model file to this file instead of standard output
      - use: force

  - name: analyze
    about: >-
      Identifiability analysis: how many geometric parameters a measuring rig identifies, which ones, and
      the relations binding the others (SVD of the aggregated Jacobian)
    options:
      - use: model
      - use: rig
      - use: json
      - name: --as-written
        help: >-
          analyse the model's own parameters instead of its complete model (for models written with explicit
          blocks, e.g. a reduced model)
      - use: report
      - name: --report
        help: >-
          also write an HTML report with plots (singular values on a log scale with the rank threshold, the
          classification and relations) and its JSON into this directory

  - name: synthesize
    about: >-
      A complete, irreducible calibration model for a measuring rig, by the paper's rules or by column
      selection; the output is a model file
    options:
      - use: model
      - use: rig
      - use: synthesis
      - use: json
      - name: --out
        help: write the model file (or with --json the JSON) to this file instead of standard output
      - use: force

  - name: plan
    about: >-
      Measurement plans: D-optimal readings per axis and their product, or N poses chosen from candidates
      (--poses)
    options:
      - use: model
      - use: rig
      - name: --measure
        help: "what the rig measures: position, pose, relative-position or relative-pose (default position)"
      - use: synthesis
      - name: --as-written
        help: plan for the model as written instead of synthesising its complete, irreducible model for the rig
      - name: --per-axis
        help: readings per joint of the axis and product plans (default 4)
      - name: --sigma
        help: measurement noise per coordinate (default 0.2mm)
      - name: --max-configurations
        integers: [1, max_configurations]
        help: largest product plan to evaluate (default 20000); checked before any plan is computed
      - name: --poses
        integers: [1, max_configurations]
        help: choose N poses from the candidates (greedy D-optimal start, then exchanges)
      - name: --candidates
        help: >-
          with --poses: a count M of random poses within the joint limits (default max(1000, 20 N)), or a
          file of reachable poses in the measurement-file format (joint columns; x, y, z optional)
      - name: --criterion
        help: >-
          with --poses: d (maximise det of the information: smallest confidence volume, default), a
          (minimise the sum of the scaled variances), e (maximise the smallest eigenvalue: best worst
          direction); see docs/estimation.md
      - name: --max-sweeps
        integers: [1, 10000]
        help: "with --poses: exchange sweeps at most (default 50)"
      - name: --out
        help: "with --poses: write the plan's joint columns in the measurement-file format"
      - name: --placement
        help: >-
          with --poses and a relative rig: its nominal place, the robot base in the measuring frame,
          x,y,z,rx,ry,rz (as simulate takes it), from which the candidates are seen
      - name: --field-of-view
        help: >-
          with --placement: the camera's full cone angle about its z axis (e.g. 60deg); only candidates whose
          marker (or, with --inverse-poses, target) lies within it
      - name: --max-tilt
        help: >-
          with --placement: the largest angle between the seen frame's z axis and the line of sight, either
          way (e.g. 30deg for a reflector's acceptance angle)
      - name: --distance
        help: "with --placement: the nearest and farthest distance of the seen frame, e.g. 0.3m,1.2m"
      - name: --inverse-poses
        help: >-
          with --placement: the camera is on the flange and sees the measuring frame (a fixed target), as
          identify --inverse-poses reads its poses
      - use: report
      - name: --report
        help: >-
          also write an HTML report with plots (singular values with the rank threshold, predicted standard
          deviations) and its JSON into this directory
      - use: json
      - use: force
      - name: --force
        help: replace an existing --out file

  - name: derive
    about: J_a^T J_a and its determinant in closed form (GiNaC), with the D-optimal plan's conditions
    options:
      - name: MODEL
        required: true
        help: model file (.kin) or built-in robot name; its non-fixed parameters are the columns
      - name: --measure
        help: position (default) or pose
      - name: --normalise
        help: estimate each non-zero length L as dL / L, turning lengths into angles (the paper's eq. 31)
      - name: --latex
        help: print LaTeX instead of text
      - use: json
      - name: --max-parameters
        integers: [1, 100]
        help: refuse models with more columns (default 10)

  - name: study
    about: "The paper's simulation studies: fig1 (axis plans) or fig2 (SCARA plans)"
    options:
      - name: WHICH
        required: true
        help: fig1 or fig2
      - name: --runs
        integers: [1, max_configurations]
        help: simulated runs (default 200 per point for fig1, 100 for fig2)
      - name: --seed
        help: random seed (default 1)
      - name: --out
        help: directory for the CSV data and the SVG plot (gnuplot)
      - use: report
      - name: --report
        help: also write an HTML report with plots (the study's figures) and its JSON into this directory
      - name: --range
        help: >-
          fig1: the revolute joint's allowed range lo,hi, less than a full turn (default -90deg,90deg; radians
          without a unit)
      - name: --stroke
        help: "fig1: the prismatic joint's allowed stroke lo,hi (default 0,0.4m; metres without a unit)"
      - use: force
      - name: --force
        help: replace existing CSV files
      - use: json

  - name: simulate
    about: Write measurements of a simulated arm whose geometry is off nominal
    options:
      - use: model
      - name: --out
        required: true
        help: measurement file to write
      - name: --truth-out
        help: also write the simulated arm's true parameters as a model file
      - name: --tool-point
        help: >-
          the measured point x,y,z in the end frame, metres unless a unit is given (default: the model's; a
          URDF has none)
      - name: --measure
        help: >-
          position (default), pose, or relative-position / relative-pose: measured in a frame at
          --placement
      - name: --placement
        help: >-
          relative rigs: the robot base's pose in the measuring frame, x,y,z,rx,ry,rz (block Tx Ty Tz Rx Ry
          Rz; every value with its unit, or none for metres and radians)
      - name: --configurations
        integers: [0, max_configurations]
        help: N random configurations within the joint limits, at most {max_configurations}
      - name: --per-axis
        help: product of n D-optimal readings per joint
      - name: --axes
        integers: [0, max_configurations]
        help: "axis experiment: each joint alone through n D-optimal readings, the others at rest (0, or the middle of limits that exclude 0)"
      - name: --plan
        help: the configurations of a plan file (kinsynth plan --poses N --out FILE)
      - name: --max-configurations
        integers: [1, max_configurations]
        help: largest plan to simulate (default 100000)
      - name: --noise
        help: measurement noise per position coordinate (default 0.05mm)
      - name: --orientation-noise
        help: >-
          pose rigs: the orientation noise per axis, an angle such as 0.01deg (default: as many radians as --noise
          has metres, 5e-5 rad for 0.05mm)
      - name: --length-error
        help: spread of the true length errors (default 1mm)
      - name: --angle-error
        help: spread of the true angle errors (default 0.05deg)
      - name: --seed
        non_negative_integer: true
        help: random seed, a non-negative integer (default 1)
      - name: --units
        help: >-
          write the values in these units, declared in the file ('# units: mm deg'); default metres and
          radians
      - name: --orientation
        help: >-
          pose measurements: the orientation as rotation-vector (rx, ry, rz; the default) or quaternion (qw,
          qx, qy, qz)
      - name: --point-ids
        help: >-
          a first column 'point' numbering the measurements, as trackers write (read it with --columns
          point=ignore)
      - name: --inverse-poses
        help: >-
          pose rigs: write every pose inverted, the measuring frame in the end frame, as a camera on the flange
          reports the fixed target it sees, with the noise in the camera's frame (read it with --inverse-poses)
      - use: force

  - name: identify-axes
    about: Identify every joint axis in closed form from measurements moving one joint at a time
    options:
      - use: model
      - name: MODEL
        help: model file (.kin, .urdf or .yaml) or built-in robot name; its joints and their types
      - name: --data
        required: true
        help: measurement file; each row moves one joint, the others at rest (zero, or where their limits put them; read from the file)
      - name: --out
        help: write the identified model to this file
      - use: data-format
      - use: force
      - name: --force
        help: replace an existing output file
      - use: json

  - name: identify
    about: Estimate the model's non-fixed parameters from measurements (least squares)
    options:
      - use: model
      - name: MODEL
        help: model file (.kin, .urdf or .yaml) or built-in robot name; best a reduced model
      - use: measurement-file
      - name: --measure
        help: >-
          position, pose (default: what the file holds), or relative-position / relative-pose for a measuring
          system at an unknown place (its placement is estimated too)
      - use: data-format
      - use: sigma
      - name: --out
        help: write the calibrated robot model (without the placement) to this file
      - name: --placement-out
        help: "relative rigs: write the estimated placement (x,y,z,rx,ry,rz) to this file"
      - name: --validate
        help: also report the nominal and the calibrated model's errors on this measurement file
      - name: --holdout
        help: >-
          fit to all but this fraction of the poses (spread evenly over the file) and report the errors on the
          held-out ones (poses keep their numbers in the file; held-out poses beyond --outlier-k sigma of the
          fit are named)
      - name: --max-iterations
        integers: [1, 10000]
        help: Levenberg-Marquardt iteration limit, 1 to 10000 (default 100)
      - use: loss
      - name: --residuals-out
        help: >-
          write every measurement's residual before and after calibration, and its standardised residual, to
          this CSV file
      - name: --outlier-k
        help: name measurements whose standardised residual exceeds this many sigma (default 3)
      - use: json
      - use: force
      - use: report
      - name: --report
        help: >-
          also write an HTML report with plots (estimates with error bars, residuals per pose before and
          after) and its JSON into this directory

  - name: validate
    about: Position (and orientation) errors of a model against measurements
    options:
      - use: model
      - name: MODEL
        help: model file (.kin, .urdf or .yaml) or built-in robot name; e.g. a calibrated model
      - use: measurement-file
      - name: --measure
        help: >-
          position, pose (default: what the file holds), or relative-position / relative-pose (the measuring
          frame's placement is fitted to the data first, the robot held fixed, with a Huber loss so that a few
          bad measurements do not pull it)
      - use: data-format
      - name: --nominal
        help: also report this model (e.g. the nominal one) for comparison
      - name: --per-pose
        help: list the error of every pose
      - use: json
      - use: report
      - name: --report
        help: >-
          also write an HTML report with plots (the error of every pose, before and after calibration with
          --nominal) and its JSON into this directory

  - name: generate
    about: Write specialised, allocation-free C++ for a model
    options:
      - use: model
      - use: rig
      - name: --measure
        help: >-
          what the rig measures: position (the tool point), pose, or relative-position / relative-pose (the
          measuring frame's six placement parameters come last) (default pose)
      - use: synthesis
      - name: --as-written
        help: >-
          generate for the model as written (its non-fixed parameters) instead of synthesising its complete,
          irreducible model for the rig
      - name: --name
        help: "namespace kinsynth::generated::NAME and file NAME.hpp (default: the model's robot name)"
      - name: --out
        required: true
        help: output directory (created if missing)
      - use: force
      - name: --force
        help: overwrite files even if kinsynth did not write them

  - name: export
    about: >-
      Write a model (typically a calibrated one) as URDF, a standard or modified DH table, per-joint
      transforms in YAML, or a model file
    options:
      - use: model
      - name: --format
        required: true
        choices: [urdf, dh, mdh, yaml, kin]
        help: >-
          urdf: the original URDF (--urdf) with the chain's joint origins carrying the model, or a fresh chain;
          dh / mdh: a standard / modified (Craig, with Hayati's beta for nearly parallel axes)
          Denavit-Hartenberg table in the model language; yaml: per-joint origins, axes and offsets; kin: the
          model language
      - name: --out
        required: true
        help: file to write
      - name: --urdf
        help: >-
          the robot's original URDF, which is copied with only the joint origins of the chain --base..--tip
          changed (never modified itself)
      - use: force
      - name: --force
        help: replace an existing output file
