//! Writes the paper-like figures for the simulated demonstrations and the
//! three visitor behaviors: `cargo run -p stand-sim --example figures -- OUT_DIR`.

use std::path::PathBuf;

use stand_sim::{
    plot_timeline, plot_top_down, simulate, AgentConfig, Behavior, Demonstrator1, Demonstrator2,
    Policy, ScriptedVisitor, StopRule, Timeline, TopDown, VisitorParams, VisitorVariation,
    WorldConfig,
};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "figures".into()));
    std::fs::create_dir_all(&out)?;
    let world = WorldConfig::default();
    for name in ["demonstrator1", "demonstrator2"] {
        let make = || -> Box<dyn Policy> {
            if name == "demonstrator1" {
                Box::new(Demonstrator1::new())
            } else {
                Box::new(Demonstrator2::new())
            }
        };
        // Demonstration: slow approaching visitor, human demonstrator.
        let params = VisitorParams::sample(
            Behavior::Approach,
            &VisitorVariation::slow(Behavior::Approach),
            1,
        )?;
        let mut visitor = ScriptedVisitor::new(params, &world)?;
        let traj = simulate(
            &world,
            &mut visitor,
            &AgentConfig::human(&world, 1),
            make().as_mut(),
            &StopRule::visitor_at_stand(0.6, 90.0),
        )?;
        plot_timeline(
            &Timeline::from_trajectory(&traj),
            &format!("{name}: activations vs. d ({:.0} s)", traj.duration()),
            &out.join(format!("{name}-states.svg")),
            &out.join(format!("{name}-states.png")),
        )?;
        plot_top_down(
            &TopDown::from_trajectory(&traj, "demonstrator"),
            &format!("{name}: demonstration"),
            &out.join(format!("{name}-demo.svg")),
            &out.join(format!("{name}-demo.png")),
        )?;
        // Pepper against the three behaviors.
        for behavior in [Behavior::Approach, Behavior::PassBy, Behavior::Return] {
            let mut visitor = ScriptedVisitor::sampled(behavior, &world, 2)?;
            let traj = simulate(
                &world,
                &mut visitor,
                &AgentConfig::pepper(&world),
                make().as_mut(),
                &StopRule::duration(match behavior {
                    Behavior::Return => 25.0,
                    Behavior::Approach | Behavior::PassBy => 10.0,
                }),
            )?;
            let tag = format!("{behavior:?}").to_lowercase();
            plot_top_down(
                &TopDown::from_trajectory(&traj, "robot"),
                &format!("{name}: Pepper, {tag} visitor"),
                &out.join(format!("{name}-pepper-{tag}.svg")),
                &out.join(format!("{name}-pepper-{tag}.png")),
            )?;
        }
    }
    println!("figures written to {}", out.display());
    Ok(())
}
