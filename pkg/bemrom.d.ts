/* tslint:disable */
/* eslint-disable */
/** Panels per surface: a preset or explicit counts. */
export type BemromMesh = "auto" | "coarse" | "medium" | "paper" | { chordwise: number; spanwise: number };
/** The configuration (every field optional on input; see the README's parameter table). */
/** A row of `beam_table`. */
export interface BemromBeamStation { station: number; ei: number; gj: number; mass: number; inertia: number; cg_shift?: number; ea_shift?: number }
/** A row of `modal_damping`. */
export interface BemromModeDamping { damping: number }
/** A row of `point_masses`. */
export interface BemromPointMass { station: number; mass: number; offset?: number; inertia?: number }
export interface BemromConfig {
    sigma?: number; a?: number; x_alpha?: number; mass_ratio?: number; r_alpha?: number;
    aspect_ratio?: number; body_diameter_ratio?: number; thickness_ratio?: number;
    /** Planform: tip chord / root chord, and the quarter-chord line's sweep in degrees (aft > 0). */
    taper_ratio?: number; sweep_deg?: number;
    /** The fuselage (D > 0): lengths in chords from the nose. */
    fuselage?: { length?: number; wing_position?: number; nose_length?: number; tail_length?: number };
    mesh?: BemromMesh; spanwise_spacing?: "uniform" | "tip-cosine";
    wake_length?: number; wake_rows?: number; wake_first_row?: number; wake_model?: "linear" | "constant";
    aero_modes?: number; pressure_linearisation?: "steady" | "freestream";
    struct_modes?: number; beam_elements?: number; structural_damping?: number;
    /** The beam's tip-to-root ratios of EI, GJ, mass and inertia (1: uniform; linear between). */
    beam_taper?: { ei?: number; gj?: number; mass?: number; inertia?: number };
    speeds?: { min: number; max: number; count: number };
    /** Design dive speed V_D/(bω_θ) for the flutter margin; 0 = none. */
    design_dive_speed?: number;
    /** A trailing-edge flap (chord_fraction 0: none); x_β, r_β in semichords about the hinge. */
    flap?: {
        chord_fraction?: number; span_start?: number; span_end?: number; hinge?: "spring" | "locked";
        frequency_ratio?: number; unbalance?: number; gyration?: number;
    };
    /** A static output-feedback law through a free flap: β_c = g_w w + g_θ θ + g_ẇ ẇ + g_θ̇ θ̇ at the tip. */
    feedback?: { tip_deflection?: number; tip_twist?: number; tip_deflection_rate?: number; tip_twist_rate?: number };
    /** The flap's actuator: β_a follows β_c ideally or through a first- or second-order lag of bandwidth ω_a/ω_θ. */
    actuator?: { model?: "ideal" | "first-order" | "second-order"; bandwidth?: number; damping?: number };
    /** The beam's properties at stations η of the exposed semispan, ratios to the root's (docs/method.md §3.1). */
    beam_table?: BemromBeamStation[];
    /** Concentrated masses: station η, mass in m·b, c.g. offset aft of the elastic axis in b, own pitch inertia in m·b³. */
    point_masses?: BemromPointMass[];
    /** Structural damping by mode (row i: mode i + 1); the modes past the rows take structural_damping. */
    modal_damping?: BemromModeDamping[];
}
/** The flutter margin: U_F/V_D and whether the wing is free of flutter and divergence up to 1.2 V_D (null: the sweep cannot tell). */
export interface BemromMargin {
    design_dive_speed: number; required: number; ratio: number | null; divergence_ratio: number | null;
    clears: boolean | null; verdict: string;
}
/** A speed in m/s and knots, true and equivalent airspeed; Mach with an altitude. */
export interface BemromSiSpeed { tas: number; eas: number; tas_knots: number; eas_knots: number; mach: number | null }
/** What structureConfig returns as `reference` and siResults takes. */
export interface BemromSiReference {
    semichord: number; omega_theta: number; density: number;
    atmosphere: { altitude: number; temperature: number; pressure: number; density: number; speed_of_sound: number } | null;
}
/** What siResults returns. */
export interface BemromSiResults {
    reference: BemromSiReference; speed_scale: number;
    flutter: { speed: BemromSiSpeed; frequency_hz: number } | null; divergence: BemromSiSpeed | null;
    design_dive_speed: BemromSiSpeed | null; required: BemromSiSpeed | null; frequencies_hz: number[];
}
/** What stateSpace returns: named states [qdot_i; q_i; c_j], inputs Q_i (and flap_command), outputs (tip_deflection,
 *  tip_twist, q_i; with a free flap flap_angle, hinge_moment, tip_deflection_rate, tip_twist_rate (a lagged actuator adds the states flap_reference[, flap_reference_rate]); K the feedback
 *  law's gains over them, the closed loop A + b K C),
 *  A, B, C, D as arrays of rows, and the speed-dependent form A(U) = -(P0 + U P1)^-1 (R0 + U R1 + U^2 R2), B(U) = (P0 + U P1)^-1 E. */
export interface BemromStateSpace {
    speed: number; units: string; states: string[]; inputs: string[]; outputs: string[];
    A: number[][]; B: number[][]; C: number[][]; D: number[][];
    speed_form: { P0: number[][]; P1: number[][]; R0: number[][]; R1: number[][]; R2: number[][]; E: number[][] };
    K?: number[];
}
/** A flutter crossing: U_F/(bω_θ), ω_F/ω_θ, k_F and the branch (its in-vacuo mode, 1 = the lowest). */
export interface BemromFlutterPoint { speed: number; frequency: number; reduced_frequency: number; branch: number; speed_error: number | null; rom_speed?: number; rom_frequency?: number }
/** One structural branch (mode 1 = the lowest): the U-g (damping = Re λ/ω_θ) and U-ω
 *  (frequency = Im λ/ω_θ) data. `converged` only for the typical section's p-k solution:
 *  false where p-k found no root near the branch (those values are indicative). */
export interface BemromBranch { mode: number; speed: number[]; damping: number[]; frequency: number[]; converged?: boolean[] }
/** What analyze returns (the CLI's `flutter --format json` too); timings are [stage, milliseconds] pairs. */
export interface BemromAnalysis {
    flutter: BemromFlutterPoint | null; divergence: number | null; frequencies: number[];
    /** Each mode's modal effective mass over the wing's, in plunge and in pitch about the elastic axis. */
    mass_shares: { plunge: number; pitch: number }[];
    branches: BemromBranch[]; crossings: BemromFlutterPoint[];
    mesh: { body: number; wake: number; chordwise: number; spanwise: number };
    aero_states: number; timings: [string, number][]; warnings: string[]; config: BemromConfig;
    /** With design_dive_speed > 0. */
    margin?: BemromMargin;
    /** With a free flap: its steady derivatives per rad and the branch (mode number) that is its own. */
    flap?: {
        derivatives: { lift: number; lift_alpha: number; hinge: number; hinge_alpha: number; area: number; chord: number };
        branch: number; share: number;
        /** How well the flap command reaches each open-loop branch (mode order) at the plant's crossing reach_speed. */
        reach: number[]; reach_speed?: number;
    };
    /** With a feedback law: the open loop's flutter point and divergence (the rest is the closed loop's). */
    open_loop?: BemromOpenLoop;
}
/** What typicalSection returns: flutter (null if none up to speeds.max), divergence
 *  U_D/(bω_θ) (null when 1 + 2a ≤ 0), and the two branches, bending-like (mode 1) then
 *  torsion-like (mode 2). */
export interface BemromSectionResult {
    flutter: BemromFlutterPoint | null; divergence: number | null; branches: BemromBranch[];
}
/** One entry of an Error's `errors` list: the configuration field (null when the error
 *  is about no one field) and the message. */
export interface BemromFieldError { parameter: string | null; message: string }
/** One parameter of configSchema(): symbol, meaning, unit and what is valid as markup
 *  (`_` subscripts); the range's ends for the default configuration, with the rule when
 *  an end depends on other fields. */
export interface BemromParam {
    key: string; symbol: string; meaning: string;
    unit: string; group: string; kind: "number" | "integer" | "choice";
    default: number | string;
    range: { lo: number; hi: number; open_lo: boolean; open_hi: boolean; lo_rule: string | null; hi_rule: string | null } | null;
    choices: { value: string; label: string }[] | null;
    rule: string | null; valid: string; with_body: boolean; flag: string; note: string;
    /** What the field needs to be used: a body (D/c > 0) or a flap (c_f > 0). */
    needs: "nothing" | "body" | "flap";
    /** What a change of it makes Model.analyze(config) redo. */
    rebuilds: "aerodynamics" | "structure" | "sweep";
}
/** What configSchema returns. */
export interface BemromSchema {
    groups: string[]; params: BemromParam[];
    presets: { name: string; chordwise: number; spanwise: number }[];
    cases: { name: string; title: string; settings: [string, string][] }[];
    stages: string[]; tables: BemromTable[];
}
/** A table of rows as configSchema() and siSchema() give it (src/config/table.rs): its
 *  key, most rows, a JSON example, and its columns (`default` null: a row must give it). */
export interface BemromTable {
    key: string; max_rows: number; example: string;
    columns: { name: string; key: string; symbol: string; meaning: string; unit: string;
    lo: number; hi: number; open_lo: boolean; default: number | null; valid: string }[];
}
/** What meshPanels returns: 4 corners × (x, y, z) per body panel, in semichords (the
 *  chord is 2, x downstream, y spanwise from the root, z up), each panel's component
 *  as an index into component_names, and the mesh view's caption. */
export interface BemromMeshPanels {
    count: number; corners: Float64Array; components: Uint8Array;
    component_names: ["wing", "tip cap", "body"]; chordwise: number; spanwise: number; caption: string;
    flap: BemromMeshFlap | null; masses?: BemromMeshMass[];
}
/** A point mass on the mesh: its c.g. in semichords (z = 0) and its mass in m·b. */
export interface BemromMeshMass { at: [number, number, number]; mass: number }
/** A trailing-edge flap on the mesh: the wing aft of the hinge line between its ends'
 *  spans; the line's ends (inboard, outboard) in semichords, z = 0. */
export interface BemromMeshFlap { hinge: [[number, number, number], [number, number, number]]; locked: boolean }
/** What lastPlotsFigure returns: the figure drawPlots painted last (CSS pixels, y down),
 *  the canvas's backing-store pixels a CSS pixel, each graph's data-to-pixel frame and
 *  the primitives in paint order as {kind, data}. For tests and debugging. */
export interface BemromDrawnFigure {
    width: number; height: number; scale: number;
    frames: { graph: "damping" | "frequency"; rect: [number, number, number, number]; x: [number, number]; y: [number, number] }[];
    items: { kind: "polyline" | "polygon" | "rect" | "marker" | "text" | "beginclip" | "endclip"; data?: any }[];
}
/** One wing section's motion in a root: complex amplitudes as [re, im]. */
export interface BemromSectionMode { station: number; plunge: [number, number]; twist: [number, number]; phase_deg: number }
/** A flap on a section of a root: the hinge's x in b from the leading edge (chord 2) and
 *  the flap's rotation β (trailing edge down, rad) as [re, im], 0 when locked. */
export interface BemromSectionFlap { hinge: number; rotation: [number, number]; locked: boolean }
/** What Model.root returns: the root's eigenvalue λ/ω_θ as [re, im], the generalised
 *  coordinates, the tip and the asked section (and the flap on each, null off it), and
 *  the complex corner displacements (12 a panel, as meshPanels' corners; the largest is
 *  1 b) and ΔC_p per panel (per b). */
export interface BemromRoot {
    speed: number; branch: number; eigenvalue: [number, number]; q: [number, number][];
    tip: BemromSectionMode; section: BemromSectionMode;
    tip_flap: BemromSectionFlap | null; section_flap: BemromSectionFlap | null;
    displacement_re: Float64Array; displacement_im: Float64Array; cp_re: Float64Array; cp_im: Float64Array;
}
/** What Model.timeResponse takes (all but speed optional). */
export interface BemromTimeResponseSpec {
    speed: number; duration?: number; initial?: string; amplitude?: number; samples_per_period?: number;
}
/** What Model.timeResponse returns: time in periods of ω_θ, tip deflection (b) and tip
 *  twist (rad), and the least-stable root λ/ω_θ it should follow once the rest decay. */
export interface BemromTimeResponse {
    speed: number; initial: string; amplitude: number; time: number[]; tip_deflection: number[]; tip_twist: number[];
    eigenvalue: [number, number]; branch: number;
}
/** What Model.frequencyResponse takes (all optional): the input, the speed (default
 *  0.8 U_F), the log-spaced reduced frequencies, and whether the structure is held. */
export interface BemromFrfSpec {
    input?: "gust" | "flap_command"; speed?: number | null; k_min?: number; k_max?: number; points?: number; held?: boolean;
}
/** One output's response per unit input: real, imaginary, gain and phase (degrees) at each k. */
export interface BemromResponseChannel {
    name: string; unit: string; re: number[]; im: number[]; gain: number[]; phase: number[];
    /** With a structure in SI units: the SI unit per m/s of gust (or rad of command) and the factor to it. */
    si?: { unit: string; factor: number };
}
/** What Model.frequencyResponse returns (docs/method.md §3.12). */
export interface BemromFrequencyResponse {
    speed: number; input: string; input_unit: string; held: boolean; k: number[]; omega: number[];
    outputs: BemromResponseChannel[];
}
/** What Model.gust takes: the profile, H (b), W (bω_θ), and whether the structure is held;
 *  on a model with an SI reference H in m, W in m/s EAS, or a rule's design gust instead. */
export interface BemromGustSpec {
    profile?: "1-cos" | "step"; length?: number; amplitude?: number; held?: boolean;
    length_m?: number; amplitude_eas?: number;
    design?: { rule?: "cs-25" | "cs-23"; condition?: "cruise" | "dive"; flight_profile_factor?: number; wing_loading?: number };
}
/** What Model.tunedGust takes: the gust (its length swept) and the sweep's H range (b) and count. */
export interface BemromTunedSpec { gust?: BemromGustSpec; length_min?: number | null; length_max?: number | null; count?: number }
/** What Model.tunedGust returns: the lengths H (b), the gust's velocity at each (bω_θ; a
 *  rule's varies with H), and per output its largest and smallest value at each and its
 *  critical H. */
export interface BemromTunedGust {
    speed: number; gust: BemromGustSpec; lengths: number[]; amplitudes: number[];
    outputs: { name: string; unit: string; max: number[]; min: number[]; critical_length: number; si?: { unit: string; factor: number } }[];
    /** With a structure in SI units: [1/ω_θ in s, bω_θ in m/s]. */
    si?: [number, number];
}
/** What Model.gust returns: time (1/ω_θ), the gust at the root's leading edge, each
 *  output's history and its extremes. */
export interface BemromGustResponse {
    speed: number; gust: BemromGustSpec; time: number[]; gust_velocity: number[];
    outputs: { name: string; unit: string; values: number[]; si?: { unit: string; factor: number } }[];
    peaks: { name: string; max: number; max_time: number; min: number; min_time: number }[];
    /** With a structure in SI units: [1/ω_θ in s, bω_θ in m/s]. */
    si?: [number, number];
}
/** What Model.turbulence takes: the spectrum, σ_w (bω_θ) and the scale L (b). */
export interface BemromTurbulenceSpec { spectrum?: "von-karman" | "dryden"; intensity?: number; scale?: number }
/** What Model.turbulence returns: per output σ_y, Ā = σ_y/σ_w, N₀ (per 1/ω_θ) and its
 *  spectrum Φ_y at each k (per unit Ω = k/b), the gust's Φ_w, and the share of σ_w² the
 *  grid of k holds. */
export interface BemromTurbulenceResponse {
    speed: number; turbulence: BemromTurbulenceSpec; held: boolean; k: number[]; gust_psd: number[]; covered: number;
    outputs: { name: string; unit: string; rms: number; a_bar: number; crossings: number; psd: number[]; si?: { unit: string; factor: number } }[];
    /** With a reference: [1/ω_θ in s, bω_θ in m/s]. */
    si?: [number, number];
}
/** Curves drawn dashed/lighter under the analysis by drawPlots. */
/** With a feedback law: the open loop's flutter point, divergence and branches. */
export interface BemromOpenLoop {
    flutter: BemromFlutterPoint | null;
    divergence: number | null;
    branches: BemromBranch[];
}
export interface BemromOverlays {
    /** typicalSection(config, "theodorsen"): the 2-D strip-theory limit. */
    section?: BemromSectionResult | null;
    /** The wing alone (body_diameter_ratio 0) beside a wing-body analysis. */
    wingAlone?: BemromAnalysis | null;
    /** A closed loop's open_loop (the plant without its feedback law): dash-dotted. */
    openLoop?: BemromOpenLoop | null;
    /** A root ringed on both graphs (the mode view's). */
    selected?: { speed: number; damping: number; frequency: number } | null;
    /** "damping": the U-g graph alone across the canvas; "both" (the default): U-g and U-ω. */
    graphs?: "both" | "damping";
    /** An SI reference (siConfig's or structureConfig's): the speed axis in m/s TAS. */
    reference?: BemromSiReference | null;
}
/** One field of siSchema(): the SI form's table (src/structure/si_form.rs), symbol,
 *  meaning, unit, what is valid and the note as markup. `kind` "optional" may be left out (the
 *  tip's values: the root's; the flap's hinge: no flap; V_D: none); `when` shows a field
 *  only for that value of a choice (the air's, the flap spring's); `with_flap` fields are
 *  used only with a flap; `range` and `open` in the page's unit. */
export interface BemromSiField {
    key: string; symbol: string; meaning: string;
    unit: string; group: string; kind: "number" | "optional" | "choice";
    default: number | null; range: [number, number] | null; open: [boolean, boolean]; valid: string;
    choices: { value: string; label: string }[] | null; when: [string, string] | null; with_flap: boolean;
    note: string; rebuilds: "aerodynamics" | "structure";
}
/** What siSchema returns: the groups, the fields, the configuration's fields the form
 *  sets (`replaces`) and those the conversion reads (`reads`: the planform's). */
export interface BemromSiSchema {
    groups: string[]; fields: BemromSiField[]; replaces: string[]; reads: string[]; tables: BemromTable[];
}
/** A row of the SI form's (and a structure file's) `beam_table`: m, N·m², kg/m, kg·m²/m, the
 *  c.g. as a fraction of the local chord. */
export interface BemromSiBeamStation {
    station: number; ei: number; gj: number; mass: number; inertia: number; centre_of_gravity: number;
    /** The local elastic axis, fraction of the local chord (absent or 0: the structure's elastic_axis). */
    elastic_axis?: number;
}
/** A row of the SI form's (and a structure file's) `point_masses`: m, kg, m aft of the
 *  elastic axis, kg·m² about its own c.g. */
export interface BemromSiPointMass { station: number; mass: number; offset?: number; inertia?: number }
/** The SI form's values in the page's units (e.a., c.g. and the flap's hinge in % of the
 *  chord, the flap's ends and c.g. in m, the altitude in km); the tip's values, the flap's,
 *  the altitude, the density and V_D optional (a flap, `flap_hinge` given and not 0, needs
 *  the flap's fields and the chosen spring's). */
export interface BemromSiForm {
    chord: number; semispan: number; ei: number; ei_tip?: number | null; gj: number; gj_tip?: number | null;
    mass: number; mass_tip?: number | null; inertia: number; inertia_tip?: number | null;
    elastic_axis: number; centre_of_gravity: number;
    flap_hinge?: number | null; flap_span_start?: number | null; flap_span_end?: number | null;
    flap_spring?: "frequency" | "stiffness"; flap_frequency?: number | null; flap_hinge_stiffness?: number | null;
    flap_mass?: number | null; flap_centre_of_gravity?: number | null; flap_inertia?: number | null;
    air?: "altitude" | "density"; altitude?: number | null; density?: number | null; dive_speed_eas?: number | null;
    /** With a table its first row is the root's section (it replaces ei … centre_of_gravity). */
    beam_table?: BemromSiBeamStation[] | null; point_masses?: BemromSiPointMass[] | null;
}
/** What siConfig returns: the configuration to analyze, the reference siResults and
 *  drawPlots take, the same wing as a `--structure` file and the air as the CLI's flags. */
export interface BemromSiApplied {
    config: BemromConfig; reference: BemromSiReference;
    structure: { ei: number; gj: number; mass: number; inertia: number; elastic_axis: number; centre_of_gravity: number;
    chord: number; semispan: number; density: number; ei_tip?: number; gj_tip?: number; mass_tip?: number; inertia_tip?: number;
    flap_hinge?: number; flap_span_start?: number; flap_span_end?: number; flap_frequency?: number;
    flap_hinge_stiffness?: number; flap_mass?: number; flap_centre_of_gravity?: number; flap_inertia?: number };
    air: { altitude_km?: number; density?: number };
    /** bω_θ in m/s, and the sweep's first and last speeds in m/s TAS. */
    speed_scale: number; speeds_tas: [number, number];
}
/** A parameter study: a numeric field's values (a list, "MIN:MAX:N" or "V1,V2,…", or
 * {min, max, count}), and optionally a second field with a few values, one curve each. */
export interface BemromStudySpec {
    param: string;
    values: number[] | string | { min: number; max: number; count: number };
    series?: { param: string; values: number[] | string | { min: number; max: number; count: number } };
}
/** A field of a study: key, symbol (markup), unit, its value in the base configuration, the values studied. */
export interface BemromStudyField { key: string; symbol: string; unit: string; current: number; values: number[] }
/** One point of a study's work order. */
export interface BemromStudyPlannedPoint { value: number; series?: number; label: string; config: BemromConfig }
/** A checked study: its points in the order best run (neighbours sharing the aerodynamic ROM together). */
export interface BemromStudyPlan {
    param: BemromStudyField; series?: BemromStudyField; points: BemromStudyPlannedPoint[];
    /** Estimated CPU seconds on one core of the development machine. */
    seconds: number;
    /** With an auto mesh: [chordwise, spanwise], the finest its points take, held over the study. */
    held_mesh?: [number, number];
}
/** One point's result: `flutter` as the analysis report has it; U_D; the stages that ran. */
export interface BemromStudyPoint {
    value: number; series?: number; flutter: BemromFlutterPoint | null; divergence: number | null;
    warnings: string[]; stages: string[];
}
/** Where the flutter branch changes along a curve: between two neighbouring points. */
export interface BemromStudySwitch { series?: number; between: [number, number]; from: number; to: number }
/** A study's result: the points curve by curve, the branch switches, the mesh held (auto). */
export interface BemromStudyResult {
    param: BemromStudyField; series?: BemromStudyField; points: BemromStudyPoint[]; switches: BemromStudySwitch[];
    held_mesh?: [number, number];
}

/**
 * The model handle for JavaScript: `Model.build(config, onProgress?)` builds once;
 * `analyze(config?)` sweeps (after an update that redoes only what the changed fields
 * need: `timings` lists the stages that ran), `root(speed, branch, options?)` gives
 * the motion and pressure of one root, `timeResponse(spec)` the free response,
 * `frequencyResponse(spec)`, `gust(spec, speed)`, `tunedGust(spec, speed, onProgress?)` and
 * `turbulence(spec, speed, held)` the responses to a gust, a flap command and turbulence,
 * `stateSpace(speed)` the system, `studyPoint(point)` a study's point, and `free()`
 * releases it. The one-shot `analyze` is `Model.build(c).analyze()`.
 */
export class Model {
    private constructor();
    free(): void;
    [Symbol.dispose](): void;
    /**
     * The sweep, as the one-shot `analyze` returns it. With a `config`, the model is
     * first made that configuration's, redoing only the stages the changes need (a
     * Table 1 field keeps the aerodynamic ROM); `timings` lists the stages that ran. On
     * an invalid `config` it throws and the model is unchanged.
     */
    analyze(config: BemromConfig | undefined, on_progress: ((stage: string) => void) | undefined): BemromAnalysis;
    /**
     * Validates and builds the model of `config` (undefined: the default), calling
     * `on_progress(stage)` as each stage starts (mesh … coupling). A `reference` (a
     * wing in SI units: structureConfig's or siConfig's, of the conversion that made
     * `config`) makes it the model of that wing, as the CLI's --structure does: its
     * responses carry SI scales, its gusts may be given in SI units, and it keeps the
     * reference through `analyze(config)`.
     */
    static build(config: BemromConfig | undefined, on_progress: ((stage: string) => void) | undefined, reference: BemromSiReference | null | undefined): Model;
    /**
     * The root of `branch` (in-vacuo mode, 1 = the lowest) at `speed` (0: the in-vacuo
     * mode): its eigenvalue, the tip section's and `options.station`'s (fraction of
     * the span, default 1) plunge and twist with their phase, and as typed arrays the
     * complex corner displacements (12 a panel, as `meshPanels`' corners) and ΔC_p on
     * each panel.
     */
    root(speed: number, branch: number, options: { station?: number } | undefined): BemromRoot;
    /**
     * One point of a study plan (`studyPlan(...).points[i]`): the model is made the
     * point's configuration (a structural field keeps the aerodynamic ROM) and swept.
     * Build the model on the first point's configuration (`Model.build(point.config)`):
     * its build's stages are reported with that point.
     */
    studyPoint(point: BemromStudyPlannedPoint): BemromStudyPoint;
    /**
     * The free response at `spec.speed` from `spec.initial` ("tip-twist", "tip-plunge"
     * or "mode:N"; size `amplitude`) over `duration` periods of ω_θ, `samples_per_period`
     * samples each: exact samples of the linear system's e^{At} q̄(0).
     */
    timeResponse(spec: BemromTimeResponseSpec): BemromTimeResponse;
    /**
     * Every output's frequency response (C_L, C_m, the root's shear, bending moment
     * and torque, the tip's motion, a flap's angle and hinge moment) to a vertical gust
     * or to the flap's command, from the full-order aerodynamics.
     */
    frequencyResponse(spec: BemromFrfSpec): BemromFrequencyResponse;
    /**
     * A discrete gust's (1-cos or step) time histories of the same outputs and their
     * peaks at `speed` (default 0.8 U_F), below the flutter speed. On a model built
     * with a reference each output carries its SI unit and factor and the record its
     * time and speed scales (as frequencyResponse's, tunedGust's and turbulence's do),
     * and the gust may be given in SI units or by a rule (`length_m`, `amplitude_eas`,
     * `design`; a rule's needs the reference's altitude).
     */
    gust(spec: BemromGustSpec, speed: number | undefined): BemromGustResponse;
    /**
     * The tuned gust: each output's largest and smallest value over a sweep of the
     * gust's gradient distance H (`length_min` … `length_max`, `count` lengths; CS-25's
     * 9 to 107 m by default with its rule, else 2.5 to 100 b) at `speed`, the critical H
     * of each; `on_progress(stage)` as the stages start.
     */
    tunedGust(spec: BemromTunedSpec, speed: number | undefined, on_progress: ((stage: string) => void) | undefined): BemromTunedGust;
    /**
     * Continuous turbulence (von Kármán or Dryden) at `speed` (default 0.8 U_F), below
     * the flutter speed, the structure `held` or free (the default): every output's
     * RMS, Ā, N₀ and spectrum.
     */
    turbulence(spec: BemromTurbulenceSpec, speed: number | undefined, held: boolean | undefined): BemromTurbulenceResponse;
    /**
     * The aeroelastic system at `speed` (U/(bω_θ), in (0, 1000]) as `stateSpace` gives
     * it, from this model: no rebuild.
     */
    stateSpace(speed: number): BemromStateSpace;
    /**
     * The configuration the model is of, completed with the defaults.
     */
    readonly config: BemromConfig;
}

/**
 * The whole flutter analysis of a configuration (`Model.build(config).analyze()`).
 * `on_progress(stage)` is called as
 * each stage starts (mesh, influence, factorise, eigenanalysis, rom, structure,
 * coupling, sweep); `timings` are milliseconds per stage from `performance.now()`
 * where available.
 */
export function analyze(config: BemromConfig | undefined, on_progress: ((stage: string) => void) | undefined): BemromAnalysis;

/**
 * The branches of an `analyze` (or `typicalSection`) result as CSV, the CLI's layout:
 * `branch,speed,damping,frequency`, one row a branch and speed.
 */
export function branchesCsv(result: { branches: BemromBranch[] }): string;

/**
 * The parameter table every form of the configuration is derived from: for each field
 * its key (dotted for nested fields), symbol, meaning, unit and what is valid (markup
 * with `_` subscripts), group, kind (`number`, `integer`, `choice`), default, range
 * (ends for the default configuration, and the rule when an end depends on other
 * fields), choices, CLI flag; with the groups, the mesh presets, the paper's cases and
 * the stages an analysis announces.
 */
export function configSchema(): BemromSchema;

/**
 * The default configuration: the paper's case B, wing alone, aspect ratio 2, auto mesh.
 */
export function defaultConfig(): BemromConfig;

/**
 * Draws the panels of `mesh` (what `meshPanels` returns) on `canvas` in an oblique
 * view from upstream, above and the tip side (so the tip cap shows): filled, shaded by
 * their normal, far panels first (painter's order), coloured by component and the flap
 * (`mesh.flap`) in a colour of its own, the point masses (`mesh.masses`) as discs, with a
 * legend and an axis triad.
 */
export function drawMesh(canvas: HTMLCanvasElement, mesh: BemromMeshPanels): void;

/**
 * Draws the root `root` (what `Model.root` returns) on the panels of `mesh` (what
 * `meshPanels` returns for the same configuration) at `options.phase` (rad, default 0)
 * and display `options.scale` (b for the largest displacement, default 0.3): the
 * deformed wing coloured by ΔC_p (`options.colour`: "amplitude", "real" or
 * "imaginary") with its colour bar, over the undeformed wing ghosted.
 */
export function drawMode(canvas: HTMLCanvasElement, mesh: BemromMeshPanels, root: BemromRoot, options: { phase?: number; scale?: number; colour?: "amplitude" | "real" | "imaginary" } | undefined): void;

/**
 * Draws the U-g and U-ω graphs of `analysis` (what `analyze` returns) on `canvas`:
 * side by side when the canvas is wide, stacked otherwise, one colour per structural
 * branch with a legend, the zero-damping line and the flutter point. `overlays`
 * (`{section, wingAlone}`, both optional) are drawn dashed and lighter; `graphs:
 * "damping"` in it draws the U-g graph alone, across the canvas.
 */
export function drawPlots(canvas: HTMLCanvasElement, analysis: BemromAnalysis, overlays: BemromOverlays | undefined): void;

/**
 * Draws a section of `root` plunging and pitching in 2-D at `options.phase`: the tip
 * (or, with `options.section: true`, the root's asked station), thickness ratio
 * `options.thickness` (default 0.12), elastic axis at `options.elastic_axis` (x in b
 * from the leading edge, default 0.8), display `options.scale` (default 0.3), with the
 * amplitudes and the phase of twist relative to plunge; on a flap (`root.tip_flap` or
 * `root.section_flap`) the flap turning about its hinge.
 */
export function drawSection(canvas: HTMLCanvasElement, root: BemromRoot, options: { phase?: number; scale?: number; thickness?: number; elastic_axis?: number; section?: boolean } | undefined): void;

/**
 * Draws a frequency response (what `Model.frequencyResponse` returns): gain and phase
 * against k on logarithmic axes, a curve for each of `outputs` (their names; default
 * lift_coefficient, root_bending_moment, root_torque, tip_deflection) with its unit
 * in the legend; in SI units on a model with a reference. Throws an error of `output` for a name
 * the response has not.
 */
export function drawBode(canvas: HTMLCanvasElement, response: BemromFrequencyResponse, outputs: string[] | null | undefined): void;

/**
 * Draws a discrete gust (what `Model.gust` returns): the gust's velocity, then a graph
 * for each of `outputs` (as drawBode's) with its extremes marked; time in s with a
 * reference.
 */
export function drawGust(canvas: HTMLCanvasElement, response: BemromGustResponse, outputs: string[] | null | undefined): void;

/**
 * Draws a tuned-gust sweep (what `Model.tunedGust` returns): each of `outputs`' (as
 * drawBode's) largest value and the size of its smallest against H, the critical H
 * marked, and the rule's gust velocity when it varies; H in m with a reference.
 */
export function drawTuned(canvas: HTMLCanvasElement, sweep: BemromTunedGust, outputs: string[] | null | undefined): void;

/**
 * Draws turbulence's spectra (what `Model.turbulence` returns): the gust's Φ_w, and
 * those of `outputs` (as drawBode's) with their RMS in the legend, against k, or per
 * Hz against the frequency on a model with a reference.
 */
export function drawPsd(canvas: HTMLCanvasElement, response: BemromTurbulenceResponse, outputs: string[] | null | undefined): void;

/**
 * Draws a parameter study (what `studyResult` returns): U_F and U_D, and ω_F, against
 * the field, one curve a series value, the current value and the branch switches
 * marked; the CLI's `study --svg` figure.
 */
export function drawStudy(canvas: HTMLCanvasElement, result: BemromStudyResult): void;

/**
 * Draws a free response (what `Model.timeResponse` returns): the tip deflection and
 * twist against time with the least-stable root's envelope.
 */
export function drawTimeResponse(canvas: HTMLCanvasElement, response: BemromTimeResponse): void;

/**
 * The figure `drawPlots` painted last, for tests and debugging (the page's end-to-end
 * test reads back what the graphs show): `{width, height}` of the sheet in CSS pixels,
 * `scale` (backing-store pixels a CSS pixel: devicePixelRatio), `frames` (each graph's
 * `{graph: "damping" | "frequency", rect: [left, top, width, height], x: [lo, hi], y:
 * [lo, hi]}`: a value v across is at left + (v − lo)/(hi − lo)·width) and `items`, the
 * primitives in paint order as `{kind, data}` (see `render::figure::Primitive`); null
 * before the first draw.
 */
export function lastPlotsFigure(): BemromDrawnFigure | null;

/**
 * The body panels of a configuration's mesh, for the page's mesh view: corners as a
 * flat `Float64Array` (panel p, corner c, coordinate k at `12p + 3c + k`) and each
 * panel's component (0 wing, 1 tip cap, 2 body) as a `Uint8Array` (typed arrays
 * because the paper's mesh has 1616 panels: one copy, not 20 000 JS numbers), and the
 * mesh view's caption.
 */
export function meshPanels(config: BemromConfig | undefined): BemromMeshPanels;

/**
 * The warning for a mesh coarser than the auto mesh of `config`'s wing, or `null`.
 */
export function meshWarning(config: BemromConfig | undefined): string | null;

/**
 * The flutter margin of an analysis (its `margin`) in the CLI's words: whether it
 * clears 1.2 V_D, and why ("clears (U_F = 2.5000 = 1.250 V_D clears 1.2 V_D)").
 */
export function marginText(margin: BemromMargin): string;

/**
 * The two configurations whose flutter speeds give the error estimate of `config`'s
 * (`speedError`): its mesh with 1.5× the chordwise panels, and with 1.5× the strips. A
 * page may run them in other workers.
 */
export function refinedConfigs(config: BemromConfig | undefined): [BemromConfig, BemromConfig];

/**
 * A wing in SI units (the page's form: siSchema's fields) on `config` (its planform and
 * numerics): `{config, reference, structure, air}`. Every error of the form at once,
 * each naming its field; the configuration it makes is not validated here
 * (`validateConfig` names the Table 1 field a wing puts out of range).
 */
export function siConfig(form: BemromSiForm, config: BemromConfig | undefined): BemromSiApplied;

/**
 * The inverse of siConfig for a kept reference: the SI form of the wing whose
 * dimensionless parameters are `config`'s, with the chord, ω_θ and air of `reference`
 * and the air's choice of `kept` (the form the reference came from).
 */
export function siForm(config: BemromConfig, kept: BemromSiForm, reference: BemromSiReference): BemromSiForm;

/**
 * The SI form of an `analyze` result for the reference of `structureConfig`: U_F,
 * U_D, V_D and 1.2 V_D in m/s and knots (TAS and EAS, Mach at an altitude), f_F and the
 * in-vacuo frequencies in Hz (the `si` field of the CLI's JSON with --structure).
 */
export function siResults(analysis: BemromAnalysis, reference: BemromSiReference): BemromSiResults;

/**
 * The SI form's table: for each field its key, symbol, meaning, unit and what is valid
 * (markup), group, kind, default, range in the page's unit, the choices (the air's, the
 * flap spring's); the configuration's fields the form sets and those it reads.
 */
export function siSchema(): BemromSiSchema;

/**
 * The estimated discretisation error of a flutter speed (absolute, in bω_θ) from the
 * flutter speeds of the two `refinedConfigs` runs, `[chordwise, spanwise]`.
 */
export function speedError(speed: number, refined: Float64Array | number[]): number;

/**
 * The aeroelastic system of `config` at `speed` (U/(bω_θ), in (0, 1000]) as a state
 * space: `{speed, units, states, inputs, outputs, A, B, C, D, speed_form: {P0, P1, R0,
 * R1, R2, E}}`, the matrices as arrays of rows; the CLI's `state-space --format json`.
 * It builds the model: with one at hand, `model.stateSpace(speed)`.
 */
export function stateSpace(config: BemromConfig | undefined, speed: number): BemromStateSpace;

/**
 * A structure in SI units (the CLI's `--structure` object: ei, gj, mass, inertia,
 * elastic_axis, centre_of_gravity, chord, semispan, and density unless `air` gives it;
 * optionally the tip's values and a flap's `flap_*` fields)
 * in the air `air` (`{altitude_km}` in the 1976 standard atmosphere, or `{density}` in
 * kg/m³; undefined: the structure's density), applied to `config`: `{config, reference}`,
 * the configuration to `analyze` and the reference `siResults` converts its results with.
 */
export function structureConfig(structure: any, air: { altitude_km?: number; density?: number } | undefined, config: BemromConfig | undefined): { config: BemromConfig; reference: BemromSiReference };

/**
 * A study result (what `studyResult` returns) as `bemrom study --format csv` gives it:
 * one row a point.
 */
export function studyCsv(result: BemromStudyResult): string;

/**
 * The study figure of a result (what `drawStudy` paints) at `width` × `height` CSS
 * pixels, as data: `{width, height, items}` (the primitives, as `lastPlotsFigure`'s).
 */
export function studyFigure(result: BemromStudyResult, width: number, height: number): any;

/**
 * Checks a parameter study of `config` (undefined: the default) and returns its plan:
 * the fields, and each point's configuration in the order best run, for a pool of
 * workers (`Model.studyPoint`). Throws an error naming the field (an unknown key as a
 * configuration's; a value outside the field's range with its range; too many points,
 * or an estimated time over ten minutes, as `study.values`).
 */
export function studyPlan(config: BemromConfig | undefined, spec: BemromStudySpec): BemromStudyPlan;

/**
 * The result of the study `plan` (what `studyPlan` returned) from its points' results
 * (in the plan's order; `null` for a point not run, as after a cancel): the points
 * curve by curve and the branch switches, as `bemrom study` gives them.
 */
export function studyResult(plan: BemromStudyPlan, points: (BemromStudyPoint | null)[]): BemromStudyResult;

/**
 * The 2-D typical section of the same Table 1 parameters (`aero`: "theodorsen",
 * "jones" or "steady"), for the page's overlay.
 */
export function typicalSection(config: BemromConfig | undefined, aero: "theodorsen" | "jones" | "steady"): BemromSectionResult;

/**
 * Validates a (possibly partial) configuration and returns it completed with the
 * defaults; throws one `Error` whose `errors` property lists every invalid field as
 * `{parameter, message}` (and whose `parameter` is the first one's).
 */
export function validateConfig(config: BemromConfig): BemromConfig;



export type InitInput = RequestInfo | URL | Response | BufferSource | WebAssembly.Module;

export interface InitOutput {
    readonly memory: WebAssembly.Memory;
    readonly __wbg_model_free: (a: number, b: number) => void;
    readonly analyze: (a: any, b: number) => [number, number, number];
    readonly branchesCsv: (a: any) => [number, number, number, number];
    readonly configSchema: () => [number, number, number];
    readonly defaultConfig: () => [number, number, number];
    readonly drawBode: (a: any, b: any, c: any) => [number, number];
    readonly drawGust: (a: any, b: any, c: any) => [number, number];
    readonly drawMesh: (a: any, b: any) => [number, number];
    readonly drawMode: (a: any, b: any, c: any, d: any) => [number, number];
    readonly drawPlots: (a: any, b: any, c: any) => [number, number];
    readonly drawPsd: (a: any, b: any, c: any) => [number, number];
    readonly drawSection: (a: any, b: any, c: any) => [number, number];
    readonly drawStudy: (a: any, b: any) => [number, number];
    readonly drawTimeResponse: (a: any, b: any) => [number, number];
    readonly drawTuned: (a: any, b: any, c: any) => [number, number];
    readonly lastPlotsFigure: () => [number, number, number];
    readonly marginText: (a: any) => [number, number, number, number];
    readonly meshPanels: (a: any) => [number, number, number];
    readonly meshWarning: (a: any) => [number, number, number];
    readonly model_analyze: (a: number, b: any, c: number) => [number, number, number];
    readonly model_build: (a: any, b: number, c: any) => [number, number, number];
    readonly model_config: (a: number) => [number, number, number];
    readonly model_frequencyResponse: (a: number, b: any) => [number, number, number];
    readonly model_gust: (a: number, b: any, c: number, d: number) => [number, number, number];
    readonly model_root: (a: number, b: number, c: number, d: any) => [number, number, number];
    readonly model_stateSpace: (a: number, b: number) => [number, number, number];
    readonly model_studyPoint: (a: number, b: any) => [number, number, number];
    readonly model_timeResponse: (a: number, b: any) => [number, number, number];
    readonly model_tunedGust: (a: number, b: any, c: number, d: number, e: number) => [number, number, number];
    readonly model_turbulence: (a: number, b: any, c: number, d: number, e: number) => [number, number, number];
    readonly refinedConfigs: (a: any) => [number, number, number];
    readonly siConfig: (a: any, b: any) => [number, number, number];
    readonly siForm: (a: any, b: any, c: any) => [number, number, number];
    readonly siResults: (a: any, b: any) => [number, number, number];
    readonly siSchema: () => [number, number, number];
    readonly speedError: (a: number, b: number, c: number) => [number, number, number];
    readonly stateSpace: (a: any, b: number) => [number, number, number];
    readonly structureConfig: (a: any, b: any, c: any) => [number, number, number];
    readonly studyCsv: (a: any) => [number, number, number, number];
    readonly studyFigure: (a: any, b: number, c: number) => [number, number, number];
    readonly studyPlan: (a: any, b: any) => [number, number, number];
    readonly studyResult: (a: any, b: any) => [number, number, number];
    readonly typicalSection: (a: any, b: any) => [number, number, number];
    readonly validateConfig: (a: any) => [number, number, number];
    readonly __wbindgen_malloc: (a: number, b: number) => number;
    readonly __wbindgen_realloc: (a: number, b: number, c: number, d: number) => number;
    readonly __wbindgen_free: (a: number, b: number, c: number) => void;
    readonly __wbindgen_exn_store: (a: number) => void;
    readonly __externref_table_alloc: () => number;
    readonly __wbindgen_externrefs: WebAssembly.Table;
    readonly __externref_table_dealloc: (a: number) => void;
    readonly __wbindgen_start: () => void;
}

export type SyncInitInput = BufferSource | WebAssembly.Module;

/**
 * Instantiates the given `module`, which can either be bytes or
 * a precompiled `WebAssembly.Module`.
 *
 * @param {{ module: SyncInitInput }} module - Passing `SyncInitInput` directly is deprecated.
 *
 * @returns {InitOutput}
 */
export function initSync(module: { module: SyncInitInput } | SyncInitInput): InitOutput;

/**
 * If `module_or_path` is {RequestInfo} or {URL}, makes a request and
 * for everything else, calls `WebAssembly.instantiate` directly.
 *
 * @param {{ module_or_path: InitInput | Promise<InitInput> }} module_or_path - Passing `InitInput` directly is deprecated.
 *
 * @returns {Promise<InitOutput>}
 */
export default function __wbg_init (module_or_path?: { module_or_path: InitInput | Promise<InitInput> } | InitInput | Promise<InitInput>): Promise<InitOutput>;
