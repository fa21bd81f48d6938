use bemrom::analysis::steady_wing;
use bemrom::config::*;
use bemrom::geometry::body::BodySpec;
use bemrom::geometry::Vec3;
use bemrom::influence::{assemble, far_field, near_field, panel_influence};
use bemrom::pressure::*;
use bemrom::reference::*;
use bemrom::steady::SteadySolver;
use bemrom::surface_gradient::SurfaceGradient;

fn main() {
    // Gauss identity
    for half in [false, true] {
        let mesh = BodySpec::sphere(1.0, 12, if half { 12 } else { 24 }, half).mesh().unwrap();
        let p = Vec3::new(0.1, 0.2, -0.1);
        let mut s = 0.0;
        for pan in &mesh.panels {
            s += panel_influence(pan, &p).doublet;
            if half {
                s += panel_influence(pan, &Vec3::new(p.x, -p.y, p.z)).doublet;
            }
        }
        println!("half={half} gauss sum {s:.15} closure {:?}", mesh.closure().norm());
        let m = assemble(&mesh);
        let solver = SteadySolver::new(&mesh, &m).unwrap();
        let sol = &solver.solve(&mesh, &m, &[Vec3::x()]).unwrap()[0];
        let grad = SurfaceGradient::new(&mesh);
        let v = surface_velocity(&mesh, &grad, sol);
        let cp = pressure_coefficient(&v, &Vec3::x());
        let mut emax: f64 = 0.0;
        let mut cmax: f64 = 0.0;
        for (k, pan) in mesh.panels.iter().enumerate() {
            let x = pan.centroid.x;
            let e = (sol.phi[k] - 0.5 * x).abs() / 0.5;
            emax = emax.max(e);
            let nx = pan.normal.x;
            if nx.abs() < 0.9 {
                cmax = cmax.max((cp[k] - ellipsoid_cp(0.5, nx)).abs());
            }
        }
        println!("  phi err {emax:.4} cp err {cmax:.4}");
    }
    // far-field continuity
    let pan = bemrom::geometry::Panel::new([
        Vec3::new(-0.5, -0.5, 0.),
        Vec3::new(0.5, -0.5, 0.),
        Vec3::new(0.5, 0.5, 0.),
        Vec3::new(-0.5, 0.5, 0.),
    ]);
    for z in [0.001, 0.1, 0.5, 2.0] {
        println!("omega z={z}: {}", near_field(&pan, &Vec3::new(0., 0., z)).doublet * 4.0 * std::f64::consts::PI);
    }
    let r = FAR * pan.diameter;
    for dir in [Vec3::new(0., 0., 1.), Vec3::new(1., 0., 1.).normalize(), Vec3::new(1., 1., 0.3).normalize()] {
        let p = dir * r;
        let a = near_field(&pan, &p);
        let b = far_field(&pan, &p);
        println!(
            "switch dir {:?}: src {:.2e} dbl {:.2e}",
            dir,
            (a.source - b.source).abs() / b.source.abs(),
            (a.doublet - b.doublet).abs() / a.doublet.abs()
        );
    }
    for ar in [1.0, 3.5] {
        let cfg =
            Config { aspect_ratio: ar, mesh: MeshSpec::Custom { chordwise: 16, spanwise: 20 }, ..Config::default() };
        let r = steady_wing(&cfg, 5.0, &mut |_| {}).unwrap();
        println!(
            "AR {ar}: CLa {:.4} circ {:.4} cl(5) {:.4} root {:.4}",
            r.slope.wing, r.slope.circulation, r.cl, r.slope.sections[0]
        );
    }
}
const FAR: f64 = bemrom::influence::FAR_FIELD_FACTOR;
