# cases/heldout22: held-back set, never tune on it (see README.md)
cases:
  - id: obj-spl-vel-faster-01
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "You can get a move on, love, it's only a few splashes."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-spl-vel-slower-02
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "That's a tad quick for my liking, ease off the speed a little."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: obj-spl-vel-percent-03
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Could you go about thirty percent quicker?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.25, 1.35]}
  - id: obj-spl-vel-local-04
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Take it slowly past the knife rack, those blades are lethal."
    expect:
      outcome: change
      velocity: {at: {near: "knife rack"}, factor: down, unchanged: {near: "plug socket"}}
  - id: obj-spl-frc-more-01
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Give it a bit more elbow grease, there's tomato sauce dried on."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-spl-frc-less-02
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "You're bearing down way too hard, the grout's coming loose."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: obj-spl-frc-local-03
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Lighter round the plug socket please, I don't want it getting wet."
    expect:
      outcome: change
      force: {at: {near: "plug socket"}, factor: down, unchanged: {near: "spice rack"}}
  - id: obj-spl-frc-local-04
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Scrub a bit harder by the spice rack, that's where the curry splashes end up."
    expect:
      outcome: change
      force: {at: {near: "spice rack"}, factor: up, unchanged: {near: "plug socket"}}
  - id: obj-spl-pos-toward-01
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Get in closer to the kitchen roll holder, there's a grubby patch right under it."
    expect:
      outcome: change
      position: {at: {near: "kitchen roll holder"}, toward: "kitchen roll holder"}
  - id: obj-spl-pos-away-02
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Keep the cloth off the spice rack, you'll have my jars over."
    expect:
      outcome: change
      position: {at: {near: "spice rack"}, away_from: "spice rack"}
  - id: obj-spl-pos-up-03
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Wipe a bit higher up, the splashes go nearly to the cupboards."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29], direction: up}
  - id: obj-spl-pos-right-04
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Shift over to the right a touch, you've missed the end bit."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29], direction: right}
  - id: obj-spl-pos-down-05
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Come down a few centimetres, most of the muck is along the bottom."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29], direction: down}
  - id: obj-spl-stage-approach-01
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "No need to dawdle while you're coming over to the wall, speed that part up."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [5, 10, 15, 20, 25]}
  - id: obj-spl-stage-retreat-02
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "When you've finished and pull away, do it slower, I don't want you swinging round at me."
    expect:
      outcome: change
      velocity: {at: [30, 31], factor: down, unchanged: [5, 10, 15, 20, 25]}
  - id: obj-spl-multi-01
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Slow down a little and go easier on the tiles."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      force: {at: all, factor: down}
  - id: obj-spl-multi-02
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Press harder overall, but keep well clear of the plug socket."
    expect:
      outcome: change
      force: {at: all, factor: up}
      position: {at: {near: "plug socket"}, away_from: "plug socket"}
  - id: obj-spl-multi-03
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Quicker, please, and scoot the whole thing up a bit."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29], direction: up}
  - id: obj-spl-hist-more-01
    trajectory: scenes/kitchen-splashback.yaml
    history:
      - utterance: "Press a bit harder."
        reply: "global:\n    force: 1.5\nI'm pressing a little harder."
    utterance: "Bit more again, it's still not shifting."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-spl-hist-undo-02
    trajectory: scenes/kitchen-splashback.yaml
    history:
      - utterance: "Slow down near the knife rack."
        reply: "knife rack:\n    velocity: 1/2.0\nI'll slow down near the knife rack."
    utterance: "Oh, I've changed my mind, put it back the way you had it."
    expect:
      outcome: change
      velocity: {at: {near: "knife rack"}, factor: up, unchanged: {near: "plug socket"}}
  - id: obj-spl-hist-other-03
    trajectory: scenes/kitchen-splashback.yaml
    history:
      - utterance: "Move a bit to the left."
        reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to the left."
    utterance: "Wrong way, I meant the other way."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29], direction: right}
  - id: obj-spl-hist-meant-04
    trajectory: scenes/kitchen-splashback.yaml
    history:
      - utterance: "Go gentler near the spice rack."
        reply: "spice rack:\n    force: 1/2.0\nI'll be gentler near the spice rack."
    utterance: "Sorry, not the spice rack, I meant the knife rack."
    expect:
      outcome: change
      force: {at: {near: "knife rack"}, factor: down, unchanged: {near: "plug socket"}}
  - id: obj-spl-hist-clar-05
    trajectory: scenes/kitchen-splashback.yaml
    history:
      - utterance: "That's not right round the plug socket."
        reply: "global:\n    clarification: true\nWhat would you like me to change around the plug socket?"
    utterance: "Just go slower there, it makes me nervous."
    expect:
      outcome: change
      velocity: {at: {near: "plug socket"}, factor: down, unchanged: {near: "spice rack"}}
  - id: obj-spl-asr-01
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "could you go a little fast or than this"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-spl-asr-02
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "be more jen tell around the plug sock it"
    expect:
      outcome: change
      force: {at: {near: "plug socket"}, factor: down, unchanged: {near: "spice rack"}}
  - id: obj-spl-asr-03
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "slow down buy the spies rack"
    expect:
      outcome: change
      velocity: {at: {near: "spice rack"}, factor: down, unchanged: {near: "plug socket"}}
  - id: obj-spl-asr-04
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "can you keep a way from the kitchen role holder"
    expect:
      outcome: change
      position: {at: {near: "kitchen roll holder"}, away_from: "kitchen roll holder"}
  - id: obj-spl-stop-01
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Stop, stop, the phone's ringing."
    expect:
      outcome: stop
  - id: obj-spl-stop-02
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Please stop now, my son's home, he'll finish it off."
    expect:
      outcome: stop
  - id: obj-spl-stop-not-03
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Stop scrubbing so hard, that grout is older than you are."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-spl-stop-not-04
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Don't stop, you're doing a lovely job."
    expect:
      outcome: ignore
  - id: obj-spl-clar-01
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Hmm, no, that's not quite it."
    expect:
      outcome: clarify
  - id: obj-spl-clar-02
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Something's not right over by the spice rack."
    expect:
      outcome: clarify
  - id: obj-spl-ign-01
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "My late husband put those tiles up the year we moved in."
    expect:
      outcome: ignore
  - id: obj-spl-imp-01
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Give the extractor hood a wipe as well while you're up there."
    expect:
      outcome: no_change
  - id: obj-spl-imp-02
    trajectory: scenes/kitchen-splashback.yaml
    utterance: "Ease up on the speed when you get near the bread bin."
    expect:
      outcome: no_change
