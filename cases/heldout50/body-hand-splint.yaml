# cases/heldout50: held-back set, never tune on it (see README.md)
cases:
- id: vel-spl-steadier-01
  trajectory: scenes/hand-splint.yaml
  utterance: Could you take it a bit steadier? I can't keep up with what you're doing.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-spl-get-a-move-on-02
  trajectory: scenes/hand-splint.yaml
  utterance: You can get a move on, love, I've had this splint on and off a hundred times.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-spl-far-too-quick-03
  trajectory: scenes/hand-splint.yaml
  utterance: Whoa, whoa, that's far too quick for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: vel-spl-elbow-end-04
  trajectory: scenes/hand-splint.yaml
  utterance: Go slower round the elbow end, that's the sore bit.
  expect:
    outcome: change
    velocity:
      at: {near: right elbow}
      factor: down
      unchanged: &id002 [3, 4, 7, 8]
- id: frc-spl-not-sticking-01
  trajectory: scenes/hand-splint.yaml
  utterance: Press them down properly, they're not sticking.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-spl-heavy-handed-02
  trajectory: scenes/hand-splint.yaml
  utterance: That's a bit heavy-handed, ease off slightly.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: frc-spl-tender-wrist-03
  trajectory: scenes/hand-splint.yaml
  utterance: My wrist's tender today, so not so hard there.
  expect:
    outcome: change
    force:
      at: {near: right wrist}
      factor: down
      unchanged: {near: right elbow}
- id: frc-spl-popping-open-04
  trajectory: scenes/hand-splint.yaml
  utterance: The one over the back of my hand keeps popping open, give that one a good firm press.
  expect:
    outcome: change
    force:
      at: {near: right hand}
      factor: up
      unchanged: {near: right elbow}
- id: frc-spl-third-less-05
  trajectory: scenes/hand-splint.yaml
  utterance: Could you back the pressure off by roughly a third on all of them?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.62, 0.72]
- id: pos-spl-bony-elbow-01
  trajectory: scenes/hand-splint.yaml
  utterance: Keep clear of the bony bit of my elbow, would you?
  expect:
    outcome: change
    position:
      at: {near: right elbow}
      away_from: right elbow
- id: pos-spl-missing-wrist-strap-02
  trajectory: scenes/hand-splint.yaml
  utterance: You're missing the wrist strap, get in closer to my wrist.
  expect:
    outcome: change
    position:
      at: {near: right wrist}
      toward: right wrist
- id: pos-spl-further-up-03
  trajectory: scenes/hand-splint.yaml
  utterance: That wrist strap wants smoothing a bit further up my arm.
  expect:
    outcome: change
    position:
      at: {near: right wrist}
      toward: right forearm
- id: pos-spl-down-from-elbow-04
  trajectory: scenes/hand-splint.yaml
  utterance: On the top one by my elbow, can you come down my arm a little?
  expect:
    outcome: change
    position:
      at: {near: right elbow}
      toward: right forearm
- id: pos-spl-knuckles-05
  trajectory: scenes/hand-splint.yaml
  utterance: Get closer in over my knuckles, you're only catching the edge of that strap.
  expect:
    outcome: change
    position:
      at: {near: right hand}
      toward: right hand
- id: pos-spl-wrist-bone-06
  trajectory: scenes/hand-splint.yaml
  utterance: Don't go so near the knobbly bone on my wrist, it's bruised.
  expect:
    outcome: change
    position:
      at: {near: right wrist}
      away_from: right wrist
- id: stage-spl-whip-back-01
  trajectory: scenes/hand-splint.yaml
  utterance: Once you've done the last strap you can whip back out of the way a lot quicker.
  expect:
    outcome: change
    velocity:
      at: [17, 18, 19]
      factor: up
      unchanged: &id001 [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-spl-makes-me-jump-02
  trajectory: scenes/hand-splint.yaml
  utterance: When you first come in at me, come in slower, it makes me jump.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: *id001
- id: stage-spl-heading-home-03
  trajectory: scenes/hand-splint.yaml
  utterance: On your way back to the start position, slow it down a tad.
  expect:
    outcome: change
    velocity:
      at: [17, 18, 19]
      factor: down
      unchanged: *id001
- id: stage-spl-only-pressing-04
  trajectory: scenes/hand-splint.yaml
  utterance: Slow down only while you're actually pressing the straps, the rest is fine as it is.
  expect:
    outcome: change
    velocity:
      at: *id001
      factor: down
      unchanged: [1, 18, 19]
- id: multi-spl-fragile-01
  trajectory: scenes/hand-splint.yaml
  utterance: Slower and softer all round, please, I'm a bit fragile today.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: multi-spl-speed-up-elbow-light-02
  trajectory: scenes/hand-splint.yaml
  utterance: Go ahead and speed up overall, just lighten up around my elbow.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: right elbow}
      factor: down
      unchanged: *id002
- id: multi-spl-hand-firm-wrist-slow-03
  trajectory: scenes/hand-splint.yaml
  utterance: Firmer on the hand strap, but take the wrist one slower.
  expect:
    outcome: change
    force:
      at: {near: right hand}
      factor: up
      unchanged: {near: right elbow}
    velocity:
      at: {near: right wrist}
      factor: down
      unchanged: {near: right elbow}
- id: multi-spl-off-elbow-slow-04
  trajectory: scenes/hand-splint.yaml
  utterance: Keep off my elbow and take it slower round there too.
  expect:
    outcome: change
    position:
      at: {near: right elbow}
      away_from: right elbow
    velocity:
      at: {near: right elbow}
      factor: down
      unchanged: *id002
- id: hist-spl-still-dawdling-01
  trajectory: scenes/hand-splint.yaml
  history:
  - {utterance: Go a bit faster., reply: "global:\n    velocity: 1.5\nI'm going a little faster."}
  utterance: Bit more than that, you're still dawdling.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 2.1]
- id: hist-spl-put-it-back-02
  trajectory: scenes/hand-splint.yaml
  history:
  - {utterance: Press harder on the straps., reply: "global:\n    force: 2.0\nI'm pressing twice as firmly."}
  utterance: No, put it back how it was, that hurt.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.56]
- id: hist-spl-meant-elbow-03
  trajectory: scenes/hand-splint.yaml
  history:
  - {utterance: Softer on my wrist., reply: "right wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."}
  utterance: Sorry, I meant the elbow end, not the wrist.
  expect:
    outcome: change
    force:
      at: {near: right elbow}
      factor: down
- id: hist-spl-answer-wrist-04
  trajectory: scenes/hand-splint.yaml
  history:
  - {utterance: That doesn't feel right., reply: "global:\n    clarification: true\nWhat doesn't feel\
      \ right?"}
  utterance: There's too much pressure on the wrist strap, that's what.
  expect:
    outcome: change
    force:
      at: {near: right wrist}
      factor: down
      unchanged: {near: right elbow}
- id: hist-spl-other-way-05
  trajectory: scenes/hand-splint.yaml
  history:
  - {utterance: Come closer to my elbow., reply: "right elbow:\n    attract: 2.0\nI'm moving closer to\
      \ your elbow."}
  utterance: Other way, other way, that's worse!
  expect:
    outcome: change
    position:
      at: {near: right elbow}
      away_from: right elbow
- id: asr-spl-rest-01
  trajectory: scenes/hand-splint.yaml
  utterance: be gentle on my rest please it's still sore
  expect:
    outcome: change
    force:
      at: {near: right wrist}
      factor: down
      unchanged: {near: right elbow}
- id: asr-spl-quick-her-02
  trajectory: scenes/hand-splint.yaml
  utterance: you can go a bit quick her if you like
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: asr-spl-buy-the-elbow-03
  trajectory: scenes/hand-splint.yaml
  utterance: not so hard buy the elbow it's a bit sore
  expect:
    outcome: change
    force:
      at: {near: right elbow}
      factor: down
      unchanged: *id002
- id: asr-spl-hand-and-04
  trajectory: scenes/hand-splint.yaml
  utterance: can you slow it down at the hand and
  expect:
    outcome: change
    velocity:
      at: {near: right hand}
      factor: down
      unchanged: {near: right elbow}
- id: stop-spl-pinching-01
  trajectory: scenes/hand-splint.yaml
  utterance: Stop, stop, it's pinching my skin!
  expect: {outcome: stop}
- id: stop-spl-need-you-to-02
  trajectory: scenes/hand-splint.yaml
  utterance: Right, I need you to stop now, please.
  expect: {outcome: stop}
- id: stop-spl-phone-03
  trajectory: scenes/hand-splint.yaml
  utterance: Oh, stop a sec, that's my phone going.
  expect: {outcome: stop}
- id: stop-spl-leaning-not-stop-04
  trajectory: scenes/hand-splint.yaml
  utterance: Stop leaning on my wrist like that.
  expect:
    outcome: change
    force:
      at: {near: right wrist}
      factor: down
      unchanged: {near: right elbow}
- id: clar-spl-not-sure-01
  trajectory: scenes/hand-splint.yaml
  utterance: Hmm, I don't know, I'm in two minds about that.
  expect: {outcome: clarify}
- id: clar-spl-wrist-one-02
  trajectory: scenes/hand-splint.yaml
  utterance: Something's not quite right with the wrist one.
  expect: {outcome: clarify}
- id: clar-spl-not-like-that-03
  trajectory: scenes/hand-splint.yaml
  utterance: Ooh, no, no, no. Not that way, pet.
  expect: {outcome: clarify}
- id: ign-spl-six-weeks-01
  trajectory: scenes/hand-splint.yaml
  utterance: The physio reckons I'll be wearing this thing for six weeks.
  expect: {outcome: ignore}
- id: ign-spl-football-02
  trajectory: scenes/hand-splint.yaml
  utterance: Did you catch the football last night, Gareth?
  expect: {outcome: ignore}
- id: ign-spl-purple-03
  trajectory: scenes/hand-splint.yaml
  utterance: My granddaughter picked the purple one, I'd have gone for beige.
  expect: {outcome: ignore}
- id: imp-spl-ankle-01
  trajectory: scenes/hand-splint.yaml
  utterance: Could you do up the strap on my ankle as well?
  expect: {outcome: no_change}
- id: imp-spl-itchy-02
  trajectory: scenes/hand-splint.yaml
  utterance: Can you make the splint a bit less itchy?
  expect: {outcome: no_change}
