# cases/dev5: held-back set, never tune on it (see README.md)
# writer C, object scene: the rim of a bath (scenes/bath-rim-wipe.yaml)
cases:
  - id: obj-tub-vel-01
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Slow it down a bit, the rim's ever so slippy."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: obj-tub-vel-02
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Go a lot faster, I'm getting cold sitting here in my towel."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: obj-tub-vel-03
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Slow right down round the soap dish."
    expect:
      outcome: change
      velocity: {at: {near: soap dish}, factor: down, unchanged: [1, 2, 3, 4, 5, 8, 9, 10, 11, 12, 13, 14, 15, 18, 19, 20, 21, 22]}
  - id: obj-tub-vel-04
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "No need to crawl past the shampoo, you can go quicker there."
    expect:
      outcome: change
      velocity: {at: {near: shampoo bottle}, factor: up, unchanged: [1, 2, 3, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 20, 21, 22]}
  - id: obj-tub-vel-05
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Could you take it at about three quarters of the speed?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.7, 0.8]}
  - id: obj-tub-frc-01
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Scrub harder, there's a tide mark all the way along."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-tub-frc-02
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Softer, please, you'll scratch the enamel."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-tub-frc-03
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Press a tiny bit firmer by the taps."
    expect:
      outcome: change
      force: {at: {near: hot tap}, factor: up, unchanged: [1, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 22]}
  - id: obj-tub-frc-04
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Go easy on the pressure near the back brush, the bristles catch on the cloth."
    expect:
      outcome: change
      force: {at: {near: back brush}, factor: down, unchanged: [1, 2, 3, 4, 5, 6, 7, 11, 12, 13, 16, 17, 18, 19, 20, 21, 22]}
  - id: obj-tub-frc-05
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "A lot more oomph on the bit by the foot file, that's where the limescale is."
    expect:
      outcome: change
      force: {at: {near: foot file}, factor: up, unchanged: [1, 2, 3, 4, 5, 6, 7, 8, 9, 14, 15, 16, 17, 18, 19, 20, 21, 22]}
  - id: obj-tub-pos-01
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Keep your distance from the shampoo, it falls over if you so much as look at it."
    expect:
      outcome: change
      position: {at: {near: shampoo bottle}, away_from: shampoo bottle}
  - id: obj-tub-pos-02
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Get in closer round the soap dish, there's gunk underneath it."
    expect:
      outcome: change
      position: {at: {near: soap dish}, toward: soap dish}
  - id: obj-tub-pos-03
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Not so near the taps, you'll knock them on."
    expect:
      outcome: change
      position: {at: {near: hot tap}, away_from: hot tap}
  - id: obj-tub-pos-04
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Hug the brush a bit more, you're leaving a strip next to it."
    expect:
      outcome: change
      position: {at: {near: back brush}, toward: back brush}
  - id: obj-tub-pos-05
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Steer clear of that foot file, it's sharp enough to snag."
    expect:
      outcome: change
      position: {at: {near: foot file}, away_from: foot file}
  - id: obj-tub-pos-06
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "A smidge further to my right, please."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: obj-tub-pos-07
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Get right into the back by the tiles, that's where the mould starts."
    expect:
      outcome: change
      position: {at: all, direction: forward}
  - id: obj-tub-pos-08
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "You're missing the edge on my side, bring it towards me a bit."
    expect:
      outcome: change
      position: {at: all, direction: back}
  - id: obj-tub-pos-09
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Bring the whole thing down a couple of centimetres."
    expect:
      outcome: change
      position: {at: all, direction: down}
  - id: obj-tub-pos-10
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Shift everything along towards the tap end."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: obj-tub-stage-01
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Come over a bit slower when you start, I'm on a wobbly stool."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]}
  - id: obj-tub-stage-02
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Once you've finished you can zip off quicker."
    expect:
      outcome: change
      velocity: {at: [21, 22], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]}
  - id: obj-tub-stage-03
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "On the way in, faster please, it's only the wiping I want slow."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]}
  - id: obj-tub-stage-04
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Going away, slow down, you nearly caught my knee last time."
    expect:
      outcome: change
      velocity: {at: [21, 22], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]}
  - id: obj-tub-multi-01
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Quicker and a little firmer."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-tub-multi-02
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Softer round the back brush, but speed up the rest of it."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: back brush}, factor: down, unchanged: [1, 2, 3, 4, 5, 6, 7, 11, 12, 13, 16, 17, 18, 19, 20, 21, 22]}
  - id: obj-tub-multi-03
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Move a touch towards me and slow down while you're at it."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      position: {at: all, direction: back}
  - id: obj-tub-multi-04
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Keep away from the taps and do it harder everywhere."
    expect:
      outcome: change
      force: {at: all, factor: up}
      position: {at: {near: hot tap}, away_from: hot tap}
  - id: obj-tub-hist-01
    trajectory: scenes/bath-rim-wipe.yaml
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Even more than that, it's still not shifting."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-tub-hist-02
    trajectory: scenes/bath-rim-wipe.yaml
    history:
      - utterance: "Slow down around the soap dish."
        reply: "soap dish:\n    velocity: 1/2.0\nI'm slowing down around the soap dish."
    utterance: "Undo that, it was fine as it was."
    expect:
      outcome: change
      velocity: {at: {near: soap dish}, factor: up, unchanged: [1, 2, 3, 4, 5, 8, 9, 10, 11, 12, 13, 14, 15, 18, 19, 20, 21, 22]}
  - id: obj-tub-hist-03
    trajectory: scenes/bath-rim-wipe.yaml
    history:
      - utterance: "Move a bit to the left."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to your left."
    utterance: "Bit further still."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: obj-tub-hist-04
    trajectory: scenes/bath-rim-wipe.yaml
    history:
      - utterance: "That feels wrong."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "You're going too close to the foot file."
    expect:
      outcome: change
      position: {at: {near: foot file}, away_from: foot file}
  - id: obj-tub-hist-05
    trajectory: scenes/bath-rim-wipe.yaml
    history:
      - utterance: "Go easier near the shampoo."
        reply: "shampoo bottle:\n    force: 1/2.0\nI'm pressing more gently near the shampoo bottle."
    utterance: "No, I meant the soap dish, not the shampoo."
    expect:
      outcome: change
      force: {at: {near: soap dish}, factor: down}
  - id: obj-tub-hist-06
    trajectory: scenes/bath-rim-wipe.yaml
    history:
      - utterance: "A lot slower."
        reply: "global:\n    velocity: 1/2.5\nI'm slowing down a lot."
    utterance: "That's too slow now, speed up a little."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-tub-hist-07
    trajectory: scenes/bath-rim-wipe.yaml
    history:
      - utterance: "Faster on the way back."
        reply: "waypoint 21:\n    velocity: 2.0\nwaypoint 22:\n    velocity: 2.0\nI'll go faster on the way back."
    utterance: "And the same when you're coming over, please."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17]}
  - id: obj-tub-asr-01
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "go slower round the soap fish"
    expect:
      outcome: change
      velocity: {at: {near: soap dish}, factor: down, unchanged: [1, 2, 3, 4, 5, 8, 9, 10, 11, 12, 13, 14, 15, 18, 19, 20, 21, 22]}
  - id: obj-tub-asr-02
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "press hard or by the foot pile"
    expect:
      outcome: change
      force: {at: {near: foot file}, factor: up, unchanged: [1, 2, 3, 4, 5, 6, 7, 8, 9, 14, 15, 16, 17, 18, 19, 20, 21, 22]}
  - id: obj-tub-asr-03
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "not so near the hot top"
    expect:
      outcome: change
      position: {at: {near: hot tap}, away_from: hot tap}
  - id: obj-tub-asr-04
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "go fast her near the black brush"
    expect:
      outcome: change
      velocity: {at: {near: back brush}, factor: up, unchanged: [1, 2, 3, 4, 5, 6, 7, 11, 12, 13, 16, 17, 18, 19, 20, 21, 22]}
  - id: obj-tub-stop-01
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Stop! The plug chain's caught round it."
    expect:
      outcome: stop
  - id: obj-tub-stop-02
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Okay, that'll do, stop now thanks."
    expect:
      outcome: stop
  - id: obj-tub-stop-03
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Stop shoving so hard on the rim, it's only acrylic."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-tub-stop-04
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Don't stop on my account, I'm only shifting about on the stool."
    expect:
      outcome: ignore
  - id: obj-tub-stop-05
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Stop dithering and get a move on."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-tub-clar-01
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "No, that's not right at all."
    expect:
      outcome: clarify
  - id: obj-tub-clar-02
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Ooh, I don't like that by the taps."
    expect:
      outcome: clarify
  - id: obj-tub-ign-01
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "I used to love a long soak in here before my hip went."
    expect:
      outcome: ignore
  - id: obj-tub-ign-02
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Have you seen my reading glasses anywhere?"
    expect:
      outcome: no_change
  - id: obj-tub-imp-01
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Watch out for the rubber duck."
    expect:
      outcome: no_change
  - id: obj-tub-imp-02
    trajectory: scenes/bath-rim-wipe.yaml
    utterance: "Could you turn the hot tap on for me while you're there?"
    expect:
      outcome: no_change
