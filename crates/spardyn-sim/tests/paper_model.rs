//! The assembled paper case: equilibrium, stiffness, periods.
use spardyn_sim::model::Spar;
use spardyn_sim::reference::paper_a;

#[test]
fn print_paper_a() {
    let spar = Spar::build(&paper_a()).unwrap();
    println!("equilibrium {}", spar.equilibrium.transpose());
    println!(
        "initial span {} V0 {} H0 {}",
        spar.initial.span, spar.initial.vertical_force, spar.initial.horizontal_force
    );
    println!("K0 {}", spar.initial_stiffness);
    println!("M {}", spar.mass);
    let p = spar.periods(&spar.equilibrium).unwrap();
    println!(
        "periods diag {} diag+added {} eigen {}",
        p.diagonal.transpose(),
        p.diagonal_added_mass.transpose(),
        p.eigen.transpose()
    );
    println!(
        "buoyancy {} weight {}",
        spar.hydrostatics.buoyancy, spar.weight
    );
}

#[test]
fn run_paper_a() {
    use spardyn_sim::simulate::{Monitor, simulate};
    let spec = paper_a();
    let t = std::time::Instant::now();
    let out = simulate(&spec, Monitor::default()).unwrap();
    println!("elapsed {:?}", t.elapsed());
    for (i, d) in out.summary.dofs.iter().enumerate() {
        println!("{} {:?}", spardyn_sim::DOF_NAMES[i], d);
    }
    println!("iters {}", out.summary.mean_iterations);
    let mut abrupt = paper_a();
    abrupt.simulation.start = spardyn_sim::spec::StartSpec::Abrupt;
    let out = simulate(&abrupt, Monitor::default()).unwrap();
    for (i, d) in out.summary.dofs.iter().enumerate() {
        println!("abrupt {} {:?}", spardyn_sim::DOF_NAMES[i], d);
    }
}
