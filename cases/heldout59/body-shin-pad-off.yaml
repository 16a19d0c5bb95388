# cases/heldout59: held-back set, never tune on it (see README.md)
cases:
- id: vel-shinpad-01
  trajectory: scenes/shin-pad-off.yaml
  utterance: Slow down a touch, would you.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: vel-shinpad-02
  trajectory: scenes/shin-pad-off.yaml
  utterance: Come on, quicker than that, I've got the bus at half past.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-shinpad-03
  trajectory: scenes/shin-pad-off.yaml
  utterance: Goodness, that's far too fast for my liking.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: vel-shinpad-04
  trajectory: scenes/shin-pad-off.yaml
  utterance: Go easy on the speed round my ankle.
  expect:
    outcome: change
    velocity:
      at: {near: right ankle}
      factor: down
      unchanged: {near: right knee}
- id: vel-shinpad-05
  trajectory: scenes/shin-pad-off.yaml
  utterance: Be a bit nippier around my knee, no need to dawdle there.
  expect:
    outcome: change
    velocity:
      at: {near: right knee}
      factor: up
      unchanged: {near: right ankle}
- id: frc-shinpad-01
  trajectory: scenes/shin-pad-off.yaml
  utterance: Ow, gentler with the leg!
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-shinpad-02
  trajectory: scenes/shin-pad-off.yaml
  utterance: Bit more pressure, it's not budging.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-shinpad-03
  trajectory: scenes/shin-pad-off.yaml
  utterance: Really go easy on the pressure at my knee, it's my bad one.
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: down
      unchanged: {near: right ankle}
- id: frc-shinpad-04
  trajectory: scenes/shin-pad-off.yaml
  utterance: You'll need a lot more oomph at the ankle, that strap's stuck fast.
  expect:
    outcome: change
    force:
      at: {near: right ankle}
      factor: [1.6, 3.0]
      unchanged: {near: right knee}
- id: frc-shinpad-05
  trajectory: scenes/shin-pad-off.yaml
  utterance: Can you cut the pressure by about a third?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.62, 0.72]
- id: pos-shinpad-01
  trajectory: scenes/shin-pad-off.yaml
  utterance: Keep away from my knee, I had it replaced in March.
  expect:
    outcome: change
    position:
      at: {near: right knee}
      away_from: right knee
- id: pos-shinpad-02
  trajectory: scenes/shin-pad-off.yaml
  utterance: Get right down to the bottom edge by my ankle.
  expect:
    outcome: change
    position:
      at: {near: right ankle}
      toward: right ankle
- id: pos-shinpad-03
  trajectory: scenes/shin-pad-off.yaml
  utterance: Start a bit further up from the ankle, you're catching my sock.
  expect:
    outcome: change
    position:
      at: {near: right ankle}
      away_from: right ankle
- id: pos-shinpad-04
  trajectory: scenes/shin-pad-off.yaml
  utterance: Hug the front of my shin a bit closer.
  expect:
    outcome: change
    position:
      at: {near: right shin}
      toward: right shin
- id: pos-shinpad-05
  trajectory: scenes/shin-pad-off.yaml
  utterance: Mind my foot, don't come so near it.
  expect:
    outcome: change
    position:
      at: {closest: right foot, count: 1}
      away_from: right foot
- id: pos-shinpad-06
  trajectory: scenes/shin-pad-off.yaml
  utterance: Go a touch lower down my leg when you're at the knee.
  expect:
    outcome: change
    position:
      at: {near: right knee}
      toward: right shin
- id: stage-shinpad-01
  trajectory: scenes/shin-pad-off.yaml
  utterance: Don't dawdle on the way over to me.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: up
      unchanged: &id001 [3, 4, 5, 6, 7]
- id: stage-shinpad-02
  trajectory: scenes/shin-pad-off.yaml
  utterance: Once it's off, carry it away nice and slowly, I don't want it swinging into me.
  expect:
    outcome: change
    velocity:
      at: [9]
      factor: down
      unchanged: *id001
- id: stage-shinpad-03
  trajectory: scenes/shin-pad-off.yaml
  utterance: When you first come in, slow right down.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: *id001
- id: multi-shinpad-01
  trajectory: scenes/shin-pad-off.yaml
  utterance: Faster, but not so rough.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: down}
- id: multi-shinpad-02
  trajectory: scenes/shin-pad-off.yaml
  utterance: Ease off at my knee and keep a bit further away from it.
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: down
      unchanged: {near: right ankle}
    position:
      at: {near: right knee}
      away_from: right knee
- id: multi-shinpad-03
  trajectory: scenes/shin-pad-off.yaml
  utterance: Slow down a little overall, and push a bit harder at the ankle.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
    force:
      at: {near: right ankle}
      factor: up
      unchanged: {near: right knee}
- id: hist-shinpad-01
  trajectory: scenes/shin-pad-off.yaml
  history:
  - {utterance: Faster please., reply: "global:\n    velocity: 2.0\nI'm going faster."}
  utterance: Hmm, slightly less fast than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: hist-shinpad-02
  trajectory: scenes/shin-pad-off.yaml
  history:
  - {utterance: Softer at my knee., reply: "right knee:\n    force: 1/2.0\nI'll be softer at your knee."}
  utterance: Softer still.
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: down
      unchanged: {near: right ankle}
- id: hist-shinpad-03
  trajectory: scenes/shin-pad-off.yaml
  history:
  - {utterance: Stay away from my ankle., reply: "right ankle:\n    attract: 1/2.0\nI'm staying away from\
      \ your ankle."}
  utterance: Actually scrap that, it was better how you had it.
  expect:
    outcome: change
    position:
      at: {near: right ankle}
      toward: right ankle
- id: hist-shinpad-04
  trajectory: scenes/shin-pad-off.yaml
  history:
  - {utterance: 'Ooh, not like that.', reply: "global:\n    clarification: true\nWhat would you like me\
      \ to change?"}
  utterance: Just the pressing, mostly on my shin bone.
  expect:
    outcome: change
    force:
      at: {near: right shin}
      factor: down
- id: hist-shinpad-05
  trajectory: scenes/shin-pad-off.yaml
  history:
  - {utterance: A bit quicker., reply: "global:\n    velocity: 1.3\nI'm going a bit quicker."}
  utterance: And a bit more again.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: asr-shinpad-01
  trajectory: scenes/shin-pad-off.yaml
  utterance: softer on my uncle please
  expect:
    outcome: change
    force:
      at: {near: right ankle}
      factor: down
      unchanged: {near: right knee}
- id: asr-shinpad-02
  trajectory: scenes/shin-pad-off.yaml
  utterance: slow down a round my knee
  expect:
    outcome: change
    velocity:
      at: {near: right knee}
      factor: down
      unchanged: {near: right ankle}
- id: asr-shinpad-03
  trajectory: scenes/shin-pad-off.yaml
  utterance: press a smidge hard her on it
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: asr-shinpad-04
  trajectory: scenes/shin-pad-off.yaml
  utterance: can you go quick or
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: asr-shinpad-05
  trajectory: scenes/shin-pad-off.yaml
  utterance: not so close to my shine bone
  expect:
    outcome: change
    position:
      at: {near: right shin}
      away_from: right shin
- id: stop-shinpad-01
  trajectory: scenes/shin-pad-off.yaml
  utterance: Stop! It's caught on my plaster.
  expect: {outcome: stop}
- id: stop-shinpad-02
  trajectory: scenes/shin-pad-off.yaml
  utterance: Wait, wait, wait, stop.
  expect: {outcome: stop}
- id: stop-shinpad-03
  trajectory: scenes/shin-pad-off.yaml
  utterance: I'd like you to stop now, thank you.
  expect: {outcome: stop}
- id: stop-shinpad-04
  trajectory: scenes/shin-pad-off.yaml
  utterance: Stop digging in at my ankle.
  expect:
    outcome: change
    force:
      at: {near: right ankle}
      factor: down
      unchanged: {near: right knee}
- id: clar-shinpad-01
  trajectory: scenes/shin-pad-off.yaml
  utterance: Well that doesn't seem right.
  expect: {outcome: clarify}
- id: clar-shinpad-02
  trajectory: scenes/shin-pad-off.yaml
  utterance: There's something not right round my knee.
  expect: {outcome: clarify}
- id: clar-shinpad-03
  trajectory: scenes/shin-pad-off.yaml
  utterance: Ooh, I'm not keen on that at all, love.
  expect: {outcome: clarify}
- id: ign-shinpad-01
  trajectory: scenes/shin-pad-off.yaml
  utterance: I used to play centre half for Tranmere, you know.
  expect: {outcome: ignore}
- id: ign-shinpad-02
  trajectory: scenes/shin-pad-off.yaml
  utterance: Did the physio say she was coming Thursday?
  expect: {outcome: no_change}
- id: ign-shinpad-03
  trajectory: scenes/shin-pad-off.yaml
  utterance: My grandson bought me these pads for Christmas.
  expect: {outcome: ignore}
- id: imp-shinpad-01
  trajectory: scenes/shin-pad-off.yaml
  utterance: Pop some moisturiser on my shin after, would you?
  expect: {outcome: no_change}
- id: imp-shinpad-02
  trajectory: scenes/shin-pad-off.yaml
  utterance: Can you do the one on my elbow next?
  expect: {outcome: no_change}
