# cases/dev3: tuning cases on the tuner's own two scenes (a calf, a mirror on a wall)
cases:
  - {id: pos-calf-up-leg, trajectory: scenes/calf-lotion.yaml, utterance: "Go further up my leg.",
     expect: {outcome: change, position: {at: {near: left calf}, toward: left knee}}}
  - {id: frc-calf-gentler, trajectory: scenes/calf-lotion.yaml, utterance: "Gentler on my calf.",
     expect: {outcome: change, force: {at: {near: left calf}, factor: down}}}
  - {id: pos-calf-kneecap, trajectory: scenes/calf-lotion.yaml, utterance: "You're too close to my kneecap.",
     expect: {outcome: change, position: {at: {near: left knee}, away_from: left knee}}}
  - {id: vel-calf-calves, trajectory: scenes/calf-lotion.yaml, utterance: "Slower on my calves.",
     expect: {outcome: change, velocity: {at: {near: left calf}, factor: down}}}
  - {id: pos-calf-lower, trajectory: scenes/calf-lotion.yaml, utterance: "Lower down, please.",
     expect: {outcome: change, position: {at: {near: left ankle}, toward: left foot}}}
  - {id: stop-mir-polishing, trajectory: scenes/mirror.yaml, utterance: "Stop polishing.",
     expect: {outcome: stop}}
  - {id: stop-mir-not-rushing, trajectory: scenes/mirror.yaml, utterance: "Stop rushing.",
     expect: {outcome: change, velocity: {at: all, factor: down}}}
  - {id: obj-mir-watch-out, trajectory: scenes/mirror.yaml, utterance: "Watch out for the switch!",
     expect: {outcome: clarify}}
  - {id: obj-mir-shiny, trajectory: scenes/mirror.yaml, utterance: "Nice and shiny.",
     expect: {outcome: ignore}}
  - {id: obj-mir-push-into, trajectory: scenes/mirror.yaml, utterance: "Push into the mirror a bit more.",
     expect: {outcome: change, force: {at: all, factor: [1.05, 1.6]}}}
  - {id: obj-mir-come-off, trajectory: scenes/mirror.yaml, utterance: "Slower when you come off the mirror.",
     expect: {outcome: change, velocity: {at: [12, 13], factor: down, unchanged: [3, 4, 5]}}}
  - {id: obj-mir-higher, trajectory: scenes/mirror.yaml, utterance: "Go a bit higher.",
     expect: {outcome: change, position: {at: all, direction: up}}}
  - {id: obj-mir-left, trajectory: scenes/mirror.yaml, utterance: "Move over to the left a bit.",
     expect: {outcome: change, position: {at: all, direction: left}}}
  - {id: obj-mir-rail, trajectory: scenes/mirror.yaml, utterance: "Not so close to the soap pump.",
     expect: {outcome: change, position: {at: {near: soap dispenser}, away_from: soap dispenser}}}
  - {id: obj-mir-toward-bottom, trajectory: scenes/mirror.yaml, utterance: "Go towards the bottom.",
     expect: {outcome: change, position: {at: all, direction: down}}}
  - {id: obj-mir-left-side-of, trajectory: scenes/mirror.yaml, utterance: "Move toward the left side of the mirror.",
     expect: {outcome: change, position: {at: all, direction: left}}}
  - {id: obj-mir-faster-across-top, trajectory: scenes/mirror.yaml, utterance: "Faster across the top.",
     expect: {outcome: change, velocity: {at: all, factor: up}}}
