//! `bemrom mesh`: the panel mesh, its counts, closure and areas; `--svg` draws it and
//! `--obj` exports it.

use std::io::Write;

use clap::Args;
use serde_json::json;

use bemrom::geometry::Component::{self, Body, TipCap, Wing};
use bemrom::Purpose;

use crate::common::Common;
use crate::errors::Errors;
use crate::output;

#[derive(Args)]
pub struct Flags {
    #[command(flatten)]
    common: Common,
    /// Write an axonometric picture of the mesh (the half model, as analysed) to this
    /// SVG file.
    #[arg(long)]
    svg: Option<String>,
    /// Write the panels (both halves) to this Wavefront OBJ file.
    #[arg(long)]
    obj: Option<String>,
}

pub fn run(flags: Flags, out: &mut dyn Write) -> Result<(), Errors> {
    let (case, format) = flags.common.checked(&["text", "json"], Vec::new(), Purpose::Steady)?;
    let mesh = case.wing().mesh();
    let count = |c: Component| mesh.components.iter().filter(|x| **x == c).count();
    let closure = mesh.closure().norm() / mesh.wetted_area();
    if format == "json" {
        let summary = json!({
            "wing": count(Wing), "tip_cap": count(TipCap), "body": count(Body),
            "wake": mesh.wake_panels(), "strips": mesh.strips(),
            "closure": closure,
            "wetted_area": 2.0 * mesh.wetted_area(), "reference_area": mesh.reference_area,
        });
        output::json(out, &summary)?;
    } else {
        writeln!(
            out,
            "bemrom mesh: {} wing + {} tip-cap + {} body panels a half, {} wake panels ({} strips)",
            count(Wing),
            count(TipCap),
            count(Body),
            mesh.wake_panels(),
            mesh.strips()
        )?;
        writeln!(
            out,
            "  closure |Σ s n|/S = {:.1e}, wetted area (both halves) {:.4} b², exposed reference area {:.4} b²",
            closure,
            2.0 * mesh.wetted_area(),
            mesh.reference_area
        )?;
    }
    if let Some(path) = &flags.svg {
        let title = case.mesh_caption();
        let (corners, components) = bemrom::render::mesh_arrays(&mesh);
        let height = bemrom::render::fitted_height(&corners, &components, 900.0, &title);
        let marks = bemrom::render::MeshMarks::of_config(case.config());
        let figure = bemrom::render::mesh_figure(&corners, &components, &marks, 900.0, height, &title);
        output::file(path, bemrom::render::svg::to_svg(&figure))?;
    }
    if let Some(path) = &flags.obj {
        output::file(path, bemrom::render::mesh_obj(&mesh))?;
    }
    Ok(())
}
