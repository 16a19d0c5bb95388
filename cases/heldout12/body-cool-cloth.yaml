# cases/heldout12: held-back set, never tune on it (see README.md)
cases:
- id: vel-cloth-01
  trajectory: scenes/cool-cloth.yaml
  utterance: Slow down, you're rushing it.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-cloth-02
  trajectory: scenes/cool-cloth.yaml
  utterance: That's lovely, but could you be a wee bit slower?
  expect:
    outcome: change
    velocity: {at: all, factor: [0.6, 0.95]}
- id: vel-cloth-03
  trajectory: scenes/cool-cloth.yaml
  utterance: Can you go a little quicker? I feel like I've been sat here for ages.
  expect:
    outcome: change
    velocity: {at: all, factor: [1.05, 1.6]}
- id: vel-cloth-04
  trajectory: scenes/cool-cloth.yaml
  utterance: Take your time round my temples.
  expect:
    outcome: change
    velocity: {at: [4, 8, 12], factor: down, unchanged: [1, 2, 14, 15]}
- id: vel-cloth-05
  trajectory: scenes/cool-cloth.yaml
  utterance: Go at about half the speed you're going now.
  expect:
    outcome: change
    velocity: {at: all, factor: [0.47, 0.53]}
- id: vel-cloth-06
  trajectory: scenes/cool-cloth.yaml
  utterance: Could you speed up by about a third?
  expect:
    outcome: change
    velocity: {at: all, factor: [1.28, 1.39]}
- id: frc-cloth-01
  trajectory: scenes/cool-cloth.yaml
  utterance: Gently, please, I've got a splitting headache.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-cloth-02
  trajectory: scenes/cool-cloth.yaml
  utterance: You can press a tiny bit harder, it's barely touching me.
  expect:
    outcome: change
    force: {at: all, factor: [1.05, 2.0]}
- id: frc-cloth-03
  trajectory: scenes/cool-cloth.yaml
  utterance: Softer on my temples, they're throbbing.
  expect:
    outcome: change
    force: {at: [4, 8, 12], factor: down}
- id: frc-cloth-04
  trajectory: scenes/cool-cloth.yaml
  utterance: Press a little more firmly in the middle of my forehead.
  expect:
    outcome: change
    force: {at: {near: forehead}, factor: up}
- id: frc-cloth-05
  trajectory: scenes/cool-cloth.yaml
  utterance: Way too much pressure, love.
  expect:
    outcome: change
    force: {at: all, factor: [0.33, 0.56]}
- id: frc-cloth-06
  trajectory: scenes/cool-cloth.yaml
  utterance: Use about a third less pressure.
  expect:
    outcome: change
    force: {at: all, factor: [0.63, 0.7]}
- id: pos-cloth-01
  trajectory: scenes/cool-cloth.yaml
  utterance: A bit higher up, please.
  expect:
    outcome: change
    position: {at: {near: forehead}, direction: up}
- id: pos-cloth-02
  trajectory: scenes/cool-cloth.yaml
  utterance: Move it over a little to the left.
  expect:
    outcome: change
    position: {at: {near: forehead}, direction: left}
- id: pos-cloth-03
  trajectory: scenes/cool-cloth.yaml
  utterance: Lower, it wants to be more just above my eyebrows.
  expect:
    outcome: change
    position: {at: {near: forehead}, direction: down}
- id: pos-cloth-04
  trajectory: scenes/cool-cloth.yaml
  utterance: Keep away from my hairline, I've just had my hair set.
  expect:
    outcome: change
    position: {at: {near: hairline}, away_from: hairline}
- id: pos-cloth-05
  trajectory: scenes/cool-cloth.yaml
  utterance: You're a bit close to my left ear there.
  expect:
    outcome: change
    position: {at: {near: left temple}, away_from: left ear}
- id: pos-cloth-06
  trajectory: scenes/cool-cloth.yaml
  utterance: Can you reach properly into my temples? You're not quite getting there.
  expect:
    outcome: change
    position: {at: {near: left temple}, toward: left temple}
- id: pos-cloth-07
  trajectory: scenes/cool-cloth.yaml
  utterance: Not so near my eyebrows, the water runs into my eyes.
  expect:
    outcome: change
    position: {at: {near: right eyebrow}, away_from: right eyebrow}
- id: stage-cloth-01
  trajectory: scenes/cool-cloth.yaml
  utterance: Slower when you're coming up to my face, it makes me flinch.
  expect:
    outcome: change
    velocity: {at: [1, 2, 3], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12]}
- id: stage-cloth-02
  trajectory: scenes/cool-cloth.yaml
  utterance: When you take it away you can be quicker about it.
  expect:
    outcome: change
    velocity: {at: [14, 15], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12]}
- id: stage-cloth-03
  trajectory: scenes/cool-cloth.yaml
  utterance: Once you've finished, back away nice and slowly.
  expect:
    outcome: change
    velocity: {at: [14, 15], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12]}
- id: multi-cloth-01
  trajectory: scenes/cool-cloth.yaml
  utterance: Slower and softer, please, it's quite sore.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: multi-cloth-02
  trajectory: scenes/cool-cloth.yaml
  utterance: A bit higher and a bit lighter.
  expect:
    outcome: change
    position: {at: {near: forehead}, direction: up}
    force: {at: all, factor: [0.6, 0.95]}
- id: multi-cloth-03
  trajectory: scenes/cool-cloth.yaml
  utterance: Go more slowly over my temples and press a little harder on the middle of my forehead.
  expect:
    outcome: change
    velocity: {at: [4, 8, 12], factor: down, unchanged: [1, 2, 14, 15]}
    force: {at: {near: forehead}, factor: up}
- id: multi-cloth-04
  trajectory: scenes/cool-cloth.yaml
  utterance: Faster, and keep off my hairline.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    position: {at: {near: hairline}, away_from: hairline}
- id: hist-cloth-01
  trajectory: scenes/cool-cloth.yaml
  history:
  - utterance: Gentler please.
    reply: "global:\n    force: 1/2.0\nI'm being gentler."
  utterance: Even gentler than that.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: hist-cloth-02
  trajectory: scenes/cool-cloth.yaml
  history:
  - utterance: Move it a bit to the left.
    reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to your left."
  utterance: Oops, sorry, I meant the other way.
  expect:
    outcome: change
    position: {at: [5, 6, 7, 10], direction: right}
- id: hist-cloth-03
  trajectory: scenes/cool-cloth.yaml
  history:
  - utterance: Hmm, not like that.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You keep catching my eyebrows.
  expect:
    outcome: change
    position: {at: {near: left eyebrow}, away_from: left eyebrow}
- id: hist-cloth-04
  trajectory: scenes/cool-cloth.yaml
  history:
  - utterance: A little slower.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: That's better. Maybe a smidge more.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-cloth-05
  trajectory: scenes/cool-cloth.yaml
  history:
  - utterance: Harder on my forehead.
    reply: "forehead:\n    force: 2.0\nI'm pressing harder on your forehead."
  utterance: Scrap that, can you put it back the way it was?
  expect:
    outcome: change
    force: {at: {near: forehead}, factor: down}
- id: asr-cloth-01
  trajectory: scenes/cool-cloth.yaml
  utterance: jen tler on my four head please
  expect:
    outcome: change
    force: {at: {near: forehead}, factor: down}
- id: asr-cloth-02
  trajectory: scenes/cool-cloth.yaml
  utterance: slow down round my tempers
  expect:
    outcome: change
    velocity: {at: [4, 8, 12], factor: down, unchanged: [1, 2, 14, 15]}
- id: asr-cloth-03
  trajectory: scenes/cool-cloth.yaml
  utterance: a bit hire up
  expect:
    outcome: change
    position: {at: {near: forehead}, direction: up}
- id: asr-cloth-04
  trajectory: scenes/cool-cloth.yaml
  utterance: press a bit hard her
  expect:
    outcome: change
    force: {at: all, factor: [1.05, 1.6]}
- id: stop-cloth-01
  trajectory: scenes/cool-cloth.yaml
  utterance: Stop, stop, it's dripping in my eye!
  expect:
    outcome: stop
- id: stop-cloth-02
  trajectory: scenes/cool-cloth.yaml
  utterance: Can you stop, please? I've had enough for now.
  expect:
    outcome: stop
- id: stop-cloth-03
  trajectory: scenes/cool-cloth.yaml
  utterance: Whoa, whoa, whoa, stop it!
  expect:
    outcome: stop
- id: stop-cloth-04
  trajectory: scenes/cool-cloth.yaml
  utterance: Stop pushing so hard on my forehead.
  expect:
    outcome: change
    force: {at: {near: forehead}, factor: down}
- id: stop-cloth-05
  trajectory: scenes/cool-cloth.yaml
  utterance: Stop going up into my hair.
  expect:
    outcome: change
    position: {at: {near: hairline}, away_from: hairline}
- id: stop-cloth-06
  trajectory: scenes/cool-cloth.yaml
  utterance: No, don't stop, keep going, that's heavenly.
  expect:
    outcome: ignore
- id: clar-cloth-01
  trajectory: scenes/cool-cloth.yaml
  utterance: Ooh, that feels strange.
  expect:
    outcome: clarify
- id: clar-cloth-02
  trajectory: scenes/cool-cloth.yaml
  utterance: Not quite right on my left temple.
  expect:
    outcome: clarify
- id: clar-cloth-03
  trajectory: scenes/cool-cloth.yaml
  utterance: Hmm. Can you do it a different way?
  expect:
    outcome: clarify
- id: clar-cloth-04
  trajectory: scenes/cool-cloth.yaml
  utterance: I don't like that feeling at all.
  expect:
    outcome: clarify
- id: ign-cloth-01
  trajectory: scenes/cool-cloth.yaml
  utterance: I think I'm coming down with that flu that's going round.
  expect:
    outcome: ignore
- id: ign-cloth-02
  trajectory: scenes/cool-cloth.yaml
  utterance: Did my son ring while I was asleep?
  expect:
    outcome: no_change
- id: imp-cloth-01
  trajectory: scenes/cool-cloth.yaml
  utterance: Can you make the cloth a bit colder?
  expect:
    outcome: no_change
- id: imp-cloth-02
  trajectory: scenes/cool-cloth.yaml
  utterance: Would you do the back of my neck as well?
  expect:
    outcome: no_change
- id: imp-cloth-03
  trajectory: scenes/cool-cloth.yaml
  utterance: Wipe my chin too, I've dribbled my tea.
  expect:
    outcome: no_change
