// The paper's Listing 1 (grasping), with the grasping robot's library inline.
use playful_macro::playful;

playful! {
    mod grasp;
    library {
        robot grasping_robot
        resource head "pan/tilt head"
        resource arm "the grasping arm"
        target ball "the ball, as last detected"
        sensor ball_detection feeds ball
        motor head_search on head "sweeps the head to find something to look at"
        motor look_at on head targeted "keeps the target in the centre of the image"
        motor grasp on arm targeted "reaches for the target and closes the hand" | speed=0.2
        evaluation seen targeted "the target was detected recently"
        evaluation close targeted "the target is within reach" | threshold=0.5
        feature ball_distance "distance from the hand to the ball, metres"
    }
    script {
        ball_detection | out=ball
        head_search, priority of 1
        targeting ball: look_at, whenever seen, priority of 2
        targeting ball: grasp, whenever close
    }
}

use grasp::{Arm, Head, Target};

struct Scene {
    seen: bool,
    distance: f64,
}

impl grasp::World for Scene {
    fn seen(&self, target: Target) -> bool {
        assert_eq!(target, Target::Ball);
        self.seen
    }
    fn close(&self, _target: Target, threshold: f64) -> bool {
        self.distance < threshold
    }
}

fn main() {
    let mut b = grasp::Behavior::new();
    let s = b.tick(&Scene { seen: false, distance: 2.0 });
    assert_eq!(s.commands.head, Some(Head::HeadSearch));
    assert_eq!(s.commands.arm, None);
    assert!(s.sensors.ball_detection);
    let s = b.tick(&Scene { seen: true, distance: 0.3 });
    assert_eq!(s.commands.head, Some(Head::LookAt { target: Target::Ball }));
    assert_eq!(s.stopped.head, Some(Head::HeadSearch));
    assert_eq!(s.commands.arm, Some(Arm::Grasp { target: Target::Ball, speed: 0.2 }));
    assert_eq!(s.started.arm, s.commands.arm);
    let s = b.tick(&Scene { seen: true, distance: 0.3 });
    assert_eq!(s.started, grasp::Commands::NONE);
    assert_eq!(s.stopped, grasp::Commands::NONE);
    assert_eq!(grasp::NODES.len(), 4);
    assert_eq!(grasp::NODES[2].name, "look_at");
}
