# cases/heldout40: held-back set, never tune on it (see README.md)
cases:
- id: vel-tear-01
  trajectory: scenes/skin-tear.yaml
  utterance: Steady on, not so fast with that swab.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-tear-02
  trajectory: scenes/skin-tear.yaml
  utterance: You could go a fair bit quicker, honestly, it's only a scratch.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-tear-03
  trajectory: scenes/skin-tear.yaml
  utterance: Ever so slightly slower, if that's alright.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-tear-04
  trajectory: scenes/skin-tear.yaml
  utterance: Slow right down around my elbow, the skin's like tissue paper there.
  expect:
    outcome: change
    velocity:
      at: {near: right elbow}
      factor: down
      unchanged: {near: right shoulder}
- id: vel-tear-05
  trajectory: scenes/skin-tear.yaml
  utterance: Go about thirty percent faster.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.25, 1.35]
- id: frc-tear-01
  trajectory: scenes/skin-tear.yaml
  utterance: That's a bit heavy-handed, lighten up.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-tear-02
  trajectory: scenes/skin-tear.yaml
  utterance: You can press the dressing on quite a bit firmer so it sticks.
  expect:
    outcome: change
    force:
      at: &id003 [11, 12, 13]
      factor: [1.2, 3.0]
- id: frc-tear-03
  trajectory: scenes/skin-tear.yaml
  utterance: Much gentler near my shoulder, please, it's all bruised.
  expect:
    outcome: change
    force:
      at: {near: right shoulder}
      factor: down
      unchanged: {near: right elbow}
- id: frc-tear-04
  trajectory: scenes/skin-tear.yaml
  utterance: Could you put about a third more pressure on?
  expect:
    outcome: change
    force:
      at: all
      factor: [1.25, 1.42]
- id: frc-tear-05
  trajectory: scenes/skin-tear.yaml
  utterance: Lighter on the bit by my elbow, please.
  expect:
    outcome: change
    force:
      at: {near: right elbow}
      factor: down
      unchanged: {near: right shoulder}
- id: pos-tear-01
  trajectory: scenes/skin-tear.yaml
  utterance: Stay clear of my elbow, that's where it's weeping.
  expect:
    outcome: change
    position:
      at: {near: right elbow}
      away_from: right elbow
- id: pos-tear-02
  trajectory: scenes/skin-tear.yaml
  utterance: Could you work your way a bit further up my arm, love?
  expect:
    outcome: change
    position:
      at: {closest: right upper arm, count: 3}
      toward: right shoulder
- id: pos-tear-03
  trajectory: scenes/skin-tear.yaml
  utterance: Come a touch further down my arm.
  expect:
    outcome: change
    position:
      at: {near: right upper arm}
      toward: right elbow
- id: pos-tear-04
  trajectory: scenes/skin-tear.yaml
  utterance: Don't go so near my shoulder, it's sore.
  expect:
    outcome: change
    position:
      at: {near: right shoulder}
      away_from: right shoulder
- id: pos-tear-05
  trajectory: scenes/skin-tear.yaml
  utterance: Lift it a fraction higher, you're missing the top of the cut.
  expect:
    outcome: change
    position:
      at: {near: right upper arm}
      direction: up
- id: pos-tear-06
  trajectory: scenes/skin-tear.yaml
  utterance: Get in closer to the elbow end of the cut.
  expect:
    outcome: change
    position:
      at: {near: right elbow}
      toward: right elbow
- id: stage-tear-01
  trajectory: scenes/skin-tear.yaml
  utterance: Don't dawdle getting to me, it's the cleaning that needs the care.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: &id001 [3, 4, 5, 7, 8, 9, 11, 12, 13]
- id: stage-tear-02
  trajectory: scenes/skin-tear.yaml
  utterance: Ease off slowly when you've finished, don't whip it away.
  expect:
    outcome: change
    velocity:
      at: &id002 [14, 15]
      factor: down
      unchanged: *id001
- id: stage-tear-03
  trajectory: scenes/skin-tear.yaml
  utterance: In between the wipes, when it's off my arm, you can go quicker.
  expect:
    outcome: change
    velocity:
      at: [6, 10]
      factor: up
      unchanged: *id001
- id: multi-tear-01
  trajectory: scenes/skin-tear.yaml
  utterance: Gentler and slower, it stings.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: multi-tear-02
  trajectory: scenes/skin-tear.yaml
  utterance: Quicker overall, but go easy on the elbow.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: right elbow}
      factor: down
      unchanged: {near: right shoulder}
- id: multi-tear-03
  trajectory: scenes/skin-tear.yaml
  utterance: Slow down a touch and shift up toward my shoulder a bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    position:
      at: {closest: right upper arm, count: 3}
      toward: right shoulder
- id: multi-tear-04
  trajectory: scenes/skin-tear.yaml
  utterance: Firmer on the upper arm, and a bit quicker getting away afterwards.
  expect:
    outcome: change
    force:
      at: {near: right upper arm}
      factor: up
    velocity:
      at: *id002
      factor: [1.05, 1.6]
      unchanged: *id001
- id: hist-tear-01
  trajectory: scenes/skin-tear.yaml
  history:
  - {utterance: Press a little harder., reply: "global:\n    force: 1.3\nI'm pressing a little harder."}
  utterance: Go on, give it a smidge more than that again.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
- id: hist-tear-02
  trajectory: scenes/skin-tear.yaml
  history:
  - {utterance: Go slower near my elbow., reply: "right elbow:\n    velocity: 1/2.0\nI'm slowing down\
      \ near your elbow."}
  utterance: Scratch that, I meant by my shoulder.
  expect:
    outcome: change
    velocity:
      at: {near: right shoulder}
      factor: down
- id: hist-tear-03
  trajectory: scenes/skin-tear.yaml
  history:
  - {utterance: Keep away from my shoulder., reply: "right shoulder:\n    attract: 1/2.0\nI'm keeping\
      \ away from your shoulder."}
  utterance: That's too far off now, undo it.
  expect:
    outcome: change
    position:
      at: {closest: right shoulder, count: 2}
      toward: right shoulder
- id: hist-tear-04
  trajectory: scenes/skin-tear.yaml
  history:
  - {utterance: Ow., reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: You're pressing on the raw bit too hard.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: hist-tear-05
  trajectory: scenes/skin-tear.yaml
  history:
  - {utterance: A lot slower please., reply: "global:\n    velocity: 1/2.5\nI'm slowing right down."}
  utterance: That's a bit too slow now, meet me in the middle.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 2.0]
- id: asr-tear-01
  trajectory: scenes/skin-tear.yaml
  utterance: stay away from my soldier
  expect:
    outcome: change
    position:
      at: {near: right shoulder}
      away_from: right shoulder
- id: asr-tear-02
  trajectory: scenes/skin-tear.yaml
  utterance: jen till with the dressing please
  expect:
    outcome: change
    force:
      at: *id003
      factor: down
- id: asr-tear-03
  trajectory: scenes/skin-tear.yaml
  utterance: could you go a little fast her with the swab
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: asr-tear-04
  trajectory: scenes/skin-tear.yaml
  utterance: slow were near the elbow please
  expect:
    outcome: change
    velocity:
      at: {near: right elbow}
      factor: down
      unchanged: {near: right shoulder}
- id: stop-tear-01
  trajectory: scenes/skin-tear.yaml
  utterance: Stop! It's catching the edge of the skin.
  expect: {outcome: stop}
- id: stop-tear-02
  trajectory: scenes/skin-tear.yaml
  utterance: Can you stop for a minute? It's really stinging.
  expect: {outcome: stop}
- id: stop-tear-03
  trajectory: scenes/skin-tear.yaml
  utterance: Whoa, whoa, stop right now, please.
  expect: {outcome: stop}
- id: stop-tear-04
  trajectory: scenes/skin-tear.yaml
  utterance: Stop going so close to my elbow.
  expect:
    outcome: change
    position:
      at: {near: right elbow}
      away_from: right elbow
- id: clar-tear-01
  trajectory: scenes/skin-tear.yaml
  utterance: That's not how the district nurse usually does it.
  expect: {outcome: clarify}
- id: clar-tear-02
  trajectory: scenes/skin-tear.yaml
  utterance: My elbow feels a bit funny when you do that.
  expect: {outcome: clarify}
- id: clar-tear-03
  trajectory: scenes/skin-tear.yaml
  utterance: Hang on a tick, something's not right there.
  expect: {outcome: clarify}
- id: ign-tear-01
  trajectory: scenes/skin-tear.yaml
  utterance: The tea round's late again this morning.
  expect: {outcome: ignore}
- id: ign-tear-02
  trajectory: scenes/skin-tear.yaml
  utterance: I caught it on the car door getting out, silly me.
  expect: {outcome: ignore}
- id: ign-tear-03
  trajectory: scenes/skin-tear.yaml
  utterance: Are you the same robot as last week?
  expect: {outcome: no_change}
- id: imp-tear-01
  trajectory: scenes/skin-tear.yaml
  utterance: Can you make the saline a bit warmer?
  expect: {outcome: no_change}
- id: imp-tear-02
  trajectory: scenes/skin-tear.yaml
  utterance: While you're at it, do my knee as well, I scraped that too.
  expect: {outcome: no_change}
