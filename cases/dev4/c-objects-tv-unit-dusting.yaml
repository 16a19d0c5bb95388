# cases/dev4: held-back set, never tune on it (see README.md)
# Writer C. Object scene: dusting a TV unit (scenes/tv-unit-dusting.yaml).
cases:
  - id: obj-tvs-vel-01
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Steady on, you're rushing at that like a bull at a gate."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: obj-tvs-vel-02
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "It's only a bit of dust, you could go twice the speed and it'd still get it."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: obj-tvs-vel-03
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Go slower past my photo, that frame falls over if you so much as breathe on it."
    expect:
      outcome: change
      velocity: {at: {near: photo frame}, factor: down, unchanged: {near: left speaker}}
  - id: obj-tvs-vel-04
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Around the remote you can speed up a touch, it's not going anywhere."
    expect:
      outcome: change
      velocity: {at: {near: remote control}, factor: [1.03, 1.6], unchanged: {near: sound bar}}
  - id: obj-tvs-vel-05
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Drop the speed by a quarter across the board."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.72, 0.78]}
  - id: obj-tvs-frc-01
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "You're hardly touching it, you're just waving the duster about."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: obj-tvs-frc-02
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Much lighter please, that's a new unit and I don't want it scratched."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: obj-tvs-frc-03
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "By my reading glasses, can you go easy on the pressure, the lenses are ever so delicate."
    expect:
      outcome: change
      force: {at: {near: reading glasses}, factor: down, unchanged: {near: remote control}}
  - id: obj-tvs-frc-04
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "The sound bar's got sticky fingermarks all over it, so lean on it a bit more there."
    expect:
      outcome: change
      force: {at: {near: sound bar}, factor: [1.03, 1.6], unchanged: {near: remote control}}
  - id: obj-tvs-frc-05
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Add about fifty percent more pressure overall."
    expect:
      outcome: change
      force: {at: all, factor: [1.45, 1.55]}
  - id: obj-tvs-pos-01
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "You keep clipping the photo frame, give it a bit more room."
    expect:
      outcome: change
      position: {at: {near: photo frame}, away_from: photo frame}
  - id: obj-tvs-pos-02
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Get right in next to the left speaker, the dust collects in that corner."
    expect:
      outcome: change
      position: {at: {near: left speaker}, toward: left speaker}
  - id: obj-tvs-pos-03
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Keep your distance from my glasses, I've only just had them repaired."
    expect:
      outcome: change
      position: {at: {near: reading glasses}, away_from: reading glasses}
  - id: obj-tvs-pos-04
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Can you go nearer the clicker? There's a ring of crumbs round it."
    expect:
      outcome: change
      position: {at: {near: remote control}, toward: remote control}
  - id: obj-tvs-pos-05
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Don't go anywhere near the speaker bar under the telly, the wires are loose behind it."
    expect:
      outcome: change
      position: {at: {near: sound bar}, away_from: sound bar}
  - id: obj-tvs-shift-01
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Shuffle the whole thing over to the left a bit, you're missing the end."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: obj-tvs-shift-02
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Come a little nearer to me, the front edge is still dusty."
    expect:
      outcome: change
      position: {at: all, direction: back}
  - id: obj-tvs-shift-03
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "It's the strip along by the wall that needs doing, so go further away from me."
    expect:
      outcome: change
      position: {at: all, direction: forward}
  - id: obj-tvs-shift-04
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Everything about three centimetres to the right, please."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: obj-tvs-shift-05
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Can you bring the whole path down a centimetre? It's only just skimming the top."
    expect:
      outcome: change
      position: {at: all, direction: down}
  - id: obj-tvs-stage-01
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "When you're reaching over to start, go slower, you nearly had my tea over."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]}
  - id: obj-tvs-stage-02
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "After you've finished dusting you can zip back to your spot a lot quicker."
    expect:
      outcome: change
      velocity: {at: [17, 18], factor: [1.8, 3.0], unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]}
  - id: obj-tvs-stage-03
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "The dusting bit is fine speed-wise, it's the coming and going that takes an age."
    expect:
      outcome: change
      velocity: {at: [1, 2, 17, 18], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]}
  - id: obj-tvs-stage-04
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Ease up on the speed once you lift off at the end."
    expect:
      outcome: change
      velocity: {at: [17, 18], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]}
  - id: obj-tvs-multi-01
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Slower round the photo frame and don't press on it so much either."
    expect:
      outcome: change
      velocity: {at: {near: photo frame}, factor: down, unchanged: {near: left speaker}}
      force: {at: {near: photo frame}, factor: down, unchanged: {near: left speaker}}
  - id: obj-tvs-multi-02
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "A touch faster overall, and shift it a couple of centimetres towards the wall."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
      position: {at: all, direction: forward}
  - id: obj-tvs-multi-03
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Lighter all over, but closer to the remote, you keep leaving crumbs."
    expect:
      outcome: change
      force: {at: all, factor: down}
      position: {at: {near: remote control}, toward: remote control}
  - id: obj-tvs-multi-04
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Press harder on the sound bar and slow down there so it actually picks the dust up."
    expect:
      outcome: change
      force: {at: {near: sound bar}, factor: up, unchanged: {near: remote control}}
      velocity: {at: {near: sound bar}, factor: down, unchanged: {near: remote control}}
  - id: obj-tvs-multi-05
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Bit firmer overall, but keep a bit further from the left speaker, the cable sticks out the front."
    expect:
      outcome: change
      force: {at: all, factor: up}
      position: {at: {near: left speaker}, away_from: left speaker}
  - id: obj-tvs-hist-01
    trajectory: scenes/tv-unit-dusting.yaml
    history:
      - utterance: "Slow down near the photo frame."
        reply: "photo frame:\n    velocity: 1/2.0\nI'll slow down near the photo frame."
    utterance: "Even more, it's still rocking."
    expect:
      outcome: change
      velocity: {at: {near: photo frame}, factor: down, unchanged: {near: left speaker}}
  - id: obj-tvs-hist-02
    trajectory: scenes/tv-unit-dusting.yaml
    history:
      - utterance: "Move a bit to the right."
        reply: "global:\n    shift:\n        right: 0.02\nI'm moving a little to the right."
    utterance: "Oh, I've changed my mind, put it back where it was."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: obj-tvs-hist-03
    trajectory: scenes/tv-unit-dusting.yaml
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'm pressing harder."
    utterance: "Too much now, knock it back a bit."
    expect:
      outcome: change
      force: {at: all, factor: [0.55, 0.95]}
  - id: obj-tvs-hist-04
    trajectory: scenes/tv-unit-dusting.yaml
    history:
      - utterance: "That's no good near the remote."
        reply: "global:\n    clarification: true\nWhat would you like me to change near the remote control?"
    utterance: "You're practically shoving it off the edge, keep further away."
    expect:
      outcome: change
      position: {at: {near: remote control}, away_from: remote control}
  - id: obj-tvs-hist-05
    trajectory: scenes/tv-unit-dusting.yaml
    history:
      - utterance: "Go faster round the sound bar."
        reply: "sound bar:\n    velocity: 2.0\nI'll go faster around the sound bar."
    utterance: "Not the sound bar, I meant round my glasses."
    expect:
      outcome: change
      velocity: {at: {near: reading glasses}, factor: up, unchanged: {near: left speaker}}
  - id: obj-tvs-hist-06
    trajectory: scenes/tv-unit-dusting.yaml
    history:
      - utterance: "Closer to the left speaker."
        reply: "left speaker:\n    attract: 2.0\nI'll get closer to the left speaker."
    utterance: "Little bit more than that."
    expect:
      outcome: change
      position: {at: {near: left speaker}, toward: left speaker}
  - id: obj-tvs-hist-07
    trajectory: scenes/tv-unit-dusting.yaml
    history:
      - utterance: "Go slower."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Hmm, a smidge faster than that, somewhere in between would be ideal."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.15, 1.8]}
  - id: obj-tvs-asr-01
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "go slow were by the photo frame"
    expect:
      outcome: change
      velocity: {at: {near: photo frame}, factor: down, unchanged: {near: left speaker}}
  - id: obj-tvs-asr-02
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "less precious on the sound bar please"
    expect:
      outcome: change
      force: {at: {near: sound bar}, factor: down, unchanged: {near: remote control}}
  - id: obj-tvs-asr-03
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "keep away from the lift speaker"
    expect:
      outcome: change
      position: {at: {near: left speaker}, away_from: left speaker}
  - id: obj-tvs-asr-04
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "closer to the remote con troll"
    expect:
      outcome: change
      position: {at: {near: remote control}, toward: remote control}
  - id: obj-tvs-asr-05
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "could you go a bit fast her"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-tvs-stop-01
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Whoa, stop, stop, you've caught the cable!"
    expect:
      outcome: stop
  - id: obj-tvs-stop-02
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Right, stop please, the programme's starting."
    expect:
      outcome: stop
  - id: obj-tvs-stop-03
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Stop shoving my glasses about."
    expect:
      outcome: change
      position: {at: {near: reading glasses}, away_from: reading glasses}
  - id: obj-tvs-stop-04
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Could you stop being so rough with it?"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: obj-tvs-stop-05
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "I can't stop sneezing with all this dust."
    expect:
      outcome: ignore
  - id: obj-tvs-clar-01
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Eh, I'm not keen on that."
    expect:
      outcome: clarify
  - id: obj-tvs-clar-02
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "That's not quite it around the photo."
    expect:
      outcome: clarify
  - id: obj-tvs-clar-03
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Oh dear, no, that's all wrong."
    expect:
      outcome: clarify
  - id: obj-tvs-ign-01
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "That's our Jack in the photo, he's at university now."
    expect:
      outcome: ignore
  - id: obj-tvs-ign-02
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "What time does the snooker start?"
    expect:
      outcome: no_change
  - id: obj-tvs-ign-03
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Honestly, the dust in this house, it's never-ending."
    expect:
      outcome: ignore
  - id: obj-tvs-imp-01
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Do the telly screen as well while you're there."
    expect:
      outcome: no_change
  - id: obj-tvs-imp-02
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Keep away from the plant pot on the end."
    expect:
      outcome: no_change
  - id: obj-tvs-imp-03
    trajectory: scenes/tv-unit-dusting.yaml
    utterance: "Pass me my reading glasses, would you?"
    expect:
      outcome: no_change
