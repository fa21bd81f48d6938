//! Pictures of the results: the U-g and U-ω graphs and the panel mesh, drawn once as a
//! backend-neutral [`Figure`] and painted by two small back ends.
//!
//! The contract:
//!
//! * A [`Figure`] is a sheet of `width` × `height` CSS pixels (y down) and a list of
//!   primitives in paint order: polylines (colour, width, dash, opacity), filled
//!   polygons, rectangles, point markers, texts (anchor, size, weight, rotation, and
//!   subscripts from a small markup: `U_F`, `ω_θ`, `ω_{0}`) and rectangular clips. It
//!   holds every layout decision: where the graphs go, the ticks, the legend, the cut
//!   damping axis, the callouts, the mesh projection and its shading. Nothing in it
//!   depends on a drawing API, so its layout is tested natively.
//! * The builders are pure functions of the core's results: [`ug_uw_figure`] of
//!   [`Curves`] made from `&[flutter::Branch]` and the flutter point (with the optional
//!   typical-section and wing-alone [`Overlays`]), and [`mesh_figure`] of the panels'
//!   flat corner and component arrays ([`mesh_arrays`] makes them from a
//!   [`crate::geometry::Mesh`]; the page passes `meshPanels`' typed arrays) and of the
//!   flap on them ([`MeshFlap`]).
//! * A back end only paints: [`svg::to_svg`] writes one SVG element per primitive (the
//!   CLI's `--svg`); `canvas` (wasm32 only) paints on a `CanvasRenderingContext2d`
//!   at the screen's pixel ratio and exports the page's `drawPlots` and `drawMesh`.
//!   Back ends may measure text to align it; the figure's own layout uses an estimate
//!   ([`figure::text_width`]) sized for the widest usual sans-serif.
//! * One palette and one set of axis helpers: [`plot`].
//!
//! * [`mode_figure`], [`section_figure`] and [`time_response_figure`] draw one root's
//!   motion (the deformed wing coloured by ΔC_p, the tip section in 2-D) and a free
//!   response, for the page's mode view and the CLI's `mode` and `time-response`.
//!
//! * [`gust_figure`], [`bode_figure`], [`psd_figure`] and [`tuned_figure`] draw a
//!   discrete gust's time histories, a frequency response, continuous turbulence's
//!   spectra and a tuned-gust sweep's peaks ([`crate::aeroelastic::response`]) for the
//!   CLI's `gust`, `frf` and `turbulence --svg` and the page's gust view; [`select`]
//!   picks their outputs by name.
//!
//! * [`study_figure`] draws a parameter study ([`crate::study`]) for the CLI's `study
//!   --svg` and the page's study view.
//!
//! So the CLI's SVG and the page's canvas are the same picture at the same size.
//! [`mesh_obj`] exports the mesh as Wavefront OBJ beside its picture.

#[cfg(target_arch = "wasm32")]
pub mod canvas;
pub(crate) mod figure;
mod graphs;
mod gust;
mod mesh;
mod mode;
pub mod plot;
mod study;
pub mod svg;

pub use figure::Figure;
pub use graphs::{ug_uw_figure, Curve, Curves, Mark, Overlays, Selected, SpeedAxis};
pub use gust::{
    bode_figure, gust_figure, number, output_label, psd_figure, select, tuned_figure, unit_label, DEFAULT_OUTPUTS,
};
pub use mesh::{component_code, fitted_height, mesh_arrays, mesh_figure, mesh_obj, MeshFlap, MeshMarks, MeshMass};
pub use mode::{
    deformed_corners, deformed_obj, mode_figure, ramp, section_figure, time_response_figure, ColourBy, SectionFlap,
};
pub use study::study_figure;
