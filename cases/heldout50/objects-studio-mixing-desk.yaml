# cases/heldout50: held-back set, never tune on it (see README.md)
cases:
- id: obj-mix-vel-01
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Could you take it a bit steadier? It's a dusting, not a race.
  expect:
    outcome: change
    velocity: {at: all, factor: [0.45, 0.95]}
- id: obj-mix-vel-02
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: You can go twice as fast as that, honestly, there's nothing fragile on here.
  expect:
    outcome: change
    velocity: {at: all, factor: [1.85, 2.15]}
- id: obj-mix-vel-03
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Slow right down when you're going round the cans.
  expect:
    outcome: change
    velocity: {at: {near: headphones}, factor: down, unchanged: {near: fader strip}}
- id: obj-mix-vel-04
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: The faders are just flat plastic, you can pick up the pace a little over there.
  expect:
    outcome: change
    velocity: {at: {near: fader strip}, factor: up, unchanged: {near: headphones}}
- id: obj-mix-frc-01
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Give it a bit more welly, the dust's properly stuck on.
  expect:
    outcome: change
    force: {at: all, factor: [1.05, 1.8]}
- id: obj-mix-frc-02
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Ease up on the pressure around the keyboard, I don't want any keys going down.
  expect:
    outcome: change
    force: {at: {near: computer keyboard}, factor: down, unchanged: {near: fader strip}}
- id: obj-mix-frc-03
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Press about thirty percent lighter all over.
  expect:
    outcome: change
    force: {at: all, factor: [0.65, 0.75]}
- id: obj-mix-pos-01
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Get in a bit closer to the talkback mic, there's dust all round its base.
  expect:
    outcome: change
    position: {at: {near: talkback mic}, toward: talkback mic}
- id: obj-mix-pos-02
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: You're leaving a dusty ring round the speaker, get nearer to it.
  expect:
    outcome: change
    position: {at: {near: monitor speaker}, toward: monitor speaker}
- id: obj-mix-pos-03
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Keep well clear of the water bottle, I don't want it going over.
  expect:
    outcome: change
    position: {at: {near: water bottle}, away_from: water bottle}
- id: obj-mix-pos-04
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Can you scooch the whole thing over to the left an inch or so?
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-mix-pos-05
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Come back towards me a little, you're missing the front edge of the desk.
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: obj-mix-pos-06
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Raise it a tad, you keep clipping the tops of things.
  expect:
    outcome: change
    position: {at: all, direction: up}
- id: obj-mix-stage-01
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Once you're finished and heading off, no need to dawdle, go faster.
  expect:
    outcome: change
    velocity: {at: [24], factor: up, unchanged: &id001 [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20,
        21]}
- id: obj-mix-stage-02
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: When you first swing in over the desk, do it more slowly, it made me jump.
  expect:
    outcome: change
    velocity: {at: [2], factor: down, unchanged: *id001}
- id: obj-mix-multi-01
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Slower and softer near the fader strip, those faders are delicate.
  expect:
    outcome: change
    velocity: {at: {near: fader strip}, factor: down, unchanged: {near: headphones}}
    force: {at: {near: fader strip}, factor: down, unchanged: {near: headphones}}
- id: obj-mix-multi-02
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Speed up overall, but don't press so hard on the knobs.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: {near: volume knob}, factor: down, unchanged: {near: headphones}}
- id: obj-mix-multi-03
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Bit lighter everywhere and nudge it a touch to the right.
  expect:
    outcome: change
    force: {at: all, factor: [0.55, 0.95]}
    position: {at: all, direction: right}
- id: obj-mix-hist-01
  trajectory: scenes/studio-mixing-desk.yaml
  history:
  - utterance: Faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Hmm, that's a touch too quick now, back it off slightly.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-mix-hist-02
  trajectory: scenes/studio-mixing-desk.yaml
  history:
  - utterance: Gentler on the headphones.
    reply: "headphones:\n    force: 1/2.0\nI'll be gentler around the headphones."
  utterance: Gentler again, they're my good pair.
  expect:
    outcome: change
    force: {at: {near: headphones}, factor: down, unchanged: {near: fader strip}}
- id: obj-mix-hist-03
  trajectory: scenes/studio-mixing-desk.yaml
  history:
  - utterance: That's not right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's skating over the muck, you need to lean on it more.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-mix-hist-04
  trajectory: scenes/studio-mixing-desk.yaml
  history:
  - utterance: Move over to the left a bit.
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a bit to the left."
  utterance: No, sorry, I meant the other way.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-mix-asr-01
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: slow her near the head phones please
  expect:
    outcome: change
    velocity: {at: {near: headphones}, factor: down, unchanged: {near: fader strip}}
- id: obj-mix-asr-02
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: less pressure on the feeder strip
  expect:
    outcome: change
    force: {at: {near: fader strip}, factor: down, unchanged: {near: headphones}}
- id: obj-mix-asr-03
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: be a bit more jen tell round the volume knob
  expect:
    outcome: change
    force: {at: {near: volume knob}, factor: down, unchanged: {near: headphones}}
- id: obj-mix-asr-04
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: keep away from talk back Mike
  expect:
    outcome: change
    position: {at: {near: talkback mic}, away_from: talkback mic}
- id: obj-mix-stop-01
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Whoa, stop, stop.
  expect:
    outcome: stop
- id: obj-mix-stop-02
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Please stop now, we're about to record a take.
  expect:
    outcome: stop
- id: obj-mix-stop-03
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Stop going so close to the headphones, you'll knock them off the desk.
  expect:
    outcome: change
    position: {at: {near: headphones}, away_from: headphones}
- id: obj-mix-clar-01
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Hmm, no, I don't like that.
  expect:
    outcome: clarify
- id: obj-mix-clar-02
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: There's something weird about how you're doing the bit by the keyboard.
  expect:
    outcome: clarify
- id: obj-mix-clar-03
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Can you sort of... do it differently?
  expect:
    outcome: clarify
- id: obj-mix-ign-01
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: This mix has taken us three weeks, you know.
  expect:
    outcome: ignore
- id: obj-mix-ign-02
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Is the kettle on in the green room?
  expect:
    outcome: no_change
- id: obj-mix-imp-01
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Go slower round the guitar pedals.
  expect:
    outcome: no_change
- id: obj-mix-imp-02
  trajectory: scenes/studio-mixing-desk.yaml
  utterance: Give the drum machine a firmer wipe while you're at it.
  expect:
    outcome: no_change
