# cases/heldout30: held-back set, never tune on it (see README.md)
cases:
- id: vel-nail-01
  trajectory: scenes/nail-filing.yaml
  utterance: Steady on, that's far too fast.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: vel-nail-02
  trajectory: scenes/nail-filing.yaml
  utterance: You can file a bit quicker than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-nail-03
  trajectory: scenes/nail-filing.yaml
  utterance: Slower on my right hand, please.
  expect:
    outcome: change
    velocity:
      at:
        near: right fingertips
      factor: down
      unchanged:
        near: left fingertips
- id: vel-nail-04
  trajectory: scenes/nail-filing.yaml
  utterance: Could you go about thirty percent slower?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.65, 0.8]
- id: vel-nail-05
  trajectory: scenes/nail-filing.yaml
  utterance: Quicker, please, I've got the hairdresser at eleven.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: frc-nail-01
  trajectory: scenes/nail-filing.yaml
  utterance: Ow, that's pressing way too hard.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: frc-nail-02
  trajectory: scenes/nail-filing.yaml
  utterance: Bit firmer, it's not really taking anything off.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-nail-03
  trajectory: scenes/nail-filing.yaml
  utterance: Be gentler with my left hand, I've got arthritis in those fingers.
  expect:
    outcome: change
    force:
      at:
        near: left fingertips
      factor: down
      unchanged:
        near: right fingertips
- id: frc-nail-04
  trajectory: scenes/nail-filing.yaml
  utterance: You can halve the pressure.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: frc-nail-05
  trajectory: scenes/nail-filing.yaml
  utterance: A touch more pressure on the right hand, the nails are thicker there.
  expect:
    outcome: change
    force:
      at:
        near: right fingertips
      factor: up
      unchanged:
        near: left fingertips
- id: pos-nail-01
  trajectory: scenes/nail-filing.yaml
  utterance: On the left hand, come in a touch closer to the fingertips, you're barely reaching the nails.
  expect:
    outcome: change
    position:
      at:
        near: left fingertips
      toward: left fingertips
- id: pos-nail-02
  trajectory: scenes/nail-filing.yaml
  utterance: You're right up against the skin on my right hand, keep a bit further off the fingertips.
  expect:
    outcome: change
    position:
      at:
        near: right fingertips
      away_from: right fingertips
- id: pos-nail-03
  trajectory: scenes/nail-filing.yaml
  utterance: Go a tiny bit further up my fingers on the left hand.
  expect:
    outcome: change
    position:
      at:
        near: left fingertips
      toward: left knuckles
- id: pos-nail-04
  trajectory: scenes/nail-filing.yaml
  utterance: Come a bit nearer my knuckles on the right hand, you're filing thin air.
  expect:
    outcome: change
    position:
      at:
        near: right fingertips
      toward: right knuckles
- id: pos-nail-05
  trajectory: scenes/nail-filing.yaml
  utterance: Keep clear of my left knuckles, they're swollen today.
  expect:
    outcome: change
    position:
      at:
        closest: left knuckles
        count: 4
      away_from: left knuckles
- id: pos-nail-06
  trajectory: scenes/nail-filing.yaml
  utterance: Tuck in closer to the ends of my right fingers.
  expect:
    outcome: change
    position:
      at:
        near: right fingertips
      toward: right fingertips
- id: stage-nail-01
  trajectory: scenes/nail-filing.yaml
  utterance: Slow down when you first come in, it makes me flinch.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 9, 10, 11, 12]
- id: stage-nail-02
  trajectory: scenes/nail-filing.yaml
  utterance: Once you've finished, you can zip back a lot faster.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: [1.8, 3.0]
      unchanged: [3, 4, 5, 6, 9, 10, 11, 12]
- id: stage-nail-03
  trajectory: scenes/nail-filing.yaml
  utterance: Go a bit slower as you pull away from my hands at the end.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: down
      unchanged: [3, 4, 5, 6, 9, 10, 11, 12]
- id: multi-nail-01
  trajectory: scenes/nail-filing.yaml
  utterance: Lighter and slower, I'm a bit nervous.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-nail-02
  trajectory: scenes/nail-filing.yaml
  utterance: Faster on the left hand but softer on the right.
  expect:
    outcome: change
    velocity:
      at:
        near: left fingertips
      factor: up
      unchanged:
        near: right fingertips
    force:
      at:
        near: right fingertips
      factor: down
      unchanged:
        near: left fingertips
- id: multi-nail-03
  trajectory: scenes/nail-filing.yaml
  utterance: Press a touch harder and come a bit closer to my left fingertips.
  expect:
    outcome: change
    force:
      at: all
      factor: up
    position:
      at:
        near: left fingertips
      toward: left fingertips
- id: hist-nail-01
  trajectory: scenes/nail-filing.yaml
  history:
  - utterance: Slow down a little.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Even slower than that, if you would, dear.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-nail-02
  trajectory: scenes/nail-filing.yaml
  history:
  - utterance: Gentler on my left hand.
    reply: "left fingertips:\n    force: 1/2.0\nI'll be gentler on your left hand."
  utterance: Mm, do the same on the other hand.
  expect:
    outcome: change
    force:
      at:
        near: right fingertips
      factor: down
      unchanged:
        near: left fingertips
- id: hist-nail-03
  trajectory: scenes/nail-filing.yaml
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Too much, put it back how it was.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.4, 0.6]
- id: hist-nail-04
  trajectory: scenes/nail-filing.yaml
  history:
  - utterance: Hmm, that's not nice on my right hand.
    reply: "global:\n    clarification: true\nWhat would you like me to change on your right hand?"
  utterance: It's too rough, less pressure.
  expect:
    outcome: change
    force:
      at:
        near: right fingertips
      factor: down
- id: hist-nail-05
  trajectory: scenes/nail-filing.yaml
  history:
  - utterance: Slower on my left hand.
    reply: "left fingertips:\n    velocity: 1/2.0\nI'm slowing down on your left hand."
  utterance: And a bit more.
  expect:
    outcome: change
    velocity:
      at:
        near: left fingertips
      factor: down
      unchanged:
        near: right fingertips
- id: asr-nail-01
  trajectory: scenes/nail-filing.yaml
  utterance: slow her with the file please
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-nail-02
  trajectory: scenes/nail-filing.yaml
  utterance: your pressing to hard on my right hand
  expect:
    outcome: change
    force:
      at:
        near: right fingertips
      factor: down
      unchanged:
        near: left fingertips
- id: asr-nail-03
  trajectory: scenes/nail-filing.yaml
  utterance: a little fast or on the left hand
  expect:
    outcome: change
    velocity:
      at:
        near: left fingertips
      factor: up
      unchanged:
        near: right fingertips
- id: asr-nail-04
  trajectory: scenes/nail-filing.yaml
  utterance: keep a way from my left knuckle
  expect:
    outcome: change
    position:
      at:
        closest: left knuckles
        count: 4
      away_from: left knuckles
- id: asr-nail-05
  trajectory: scenes/nail-filing.yaml
  utterance: jen tel on the finger tips
  expect:
    outcome: change
    force:
      at: [3, 4, 5, 6, 9, 10, 11, 12]
      factor: down
- id: stop-nail-01
  trajectory: scenes/nail-filing.yaml
  utterance: Whoa whoa, stop, you're filing my skin!
  expect:
    outcome: stop
- id: stop-nail-02
  trajectory: scenes/nail-filing.yaml
  utterance: Please stop, that's plenty for today.
  expect:
    outcome: stop
- id: stop-nail-03
  trajectory: scenes/nail-filing.yaml
  utterance: Can you stop for a moment, my nose is itching.
  expect:
    outcome: stop
- id: stop-nail-04
  trajectory: scenes/nail-filing.yaml
  utterance: Don't stop, it's lovely, just a touch slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: clar-nail-01
  trajectory: scenes/nail-filing.yaml
  utterance: Ooh, that's a bit odd.
  expect:
    outcome: clarify
- id: clar-nail-02
  trajectory: scenes/nail-filing.yaml
  utterance: I don't like how that feels on my left hand.
  expect:
    outcome: clarify
- id: clar-nail-03
  trajectory: scenes/nail-filing.yaml
  utterance: Hmm, can you do my nails a different way?
  expect:
    outcome: clarify
- id: ign-nail-01
  trajectory: scenes/nail-filing.yaml
  utterance: I used to have lovely long nails when I was younger.
  expect:
    outcome: ignore
- id: ign-nail-02
  trajectory: scenes/nail-filing.yaml
  utterance: Did you see the snooker last night?
  expect:
    outcome: no_change
- id: ign-nail-03
  trajectory: scenes/nail-filing.yaml
  utterance: Sorry, I was talking to the nurse about my tablets.
  expect:
    outcome: ignore
- id: imp-nail-01
  trajectory: scenes/nail-filing.yaml
  utterance: Could you paint them red after?
  expect:
    outcome: no_change
- id: imp-nail-02
  trajectory: scenes/nail-filing.yaml
  utterance: Do my toenails next, they're a disgrace.
  expect:
    outcome: no_change
