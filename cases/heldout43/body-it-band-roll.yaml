# cases/heldout43: held-back set, never tune on it (see README.md)
cases:
- id: vel-itb-steadier-01
  trajectory: scenes/it-band-roll.yaml
  utterance: Could you take it a bit steadier? You're whizzing up and down my leg.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-itb-speedup-02
  trajectory: scenes/it-band-roll.yaml
  utterance: You can speed up a bit, love, we haven't got all day.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-itb-wayquick-03
  trajectory: scenes/it-band-roll.yaml
  utterance: Way too quick for me, that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: vel-itb-knee-04
  trajectory: scenes/it-band-roll.yaml
  utterance: Go slower when you're down by my knee.
  expect:
    outcome: change
    velocity:
      at: {near: right knee}
      factor: down
      unchanged: {near: right hip}
- id: vel-itb-percent-05
  trajectory: scenes/it-band-roll.yaml
  utterance: Try it about thirty percent slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.66, 0.8]
- id: frc-itb-lean-01
  trajectory: scenes/it-band-roll.yaml
  utterance: You can lean in harder than that, I can barely feel it.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-itb-easeoff-02
  trajectory: scenes/it-band-roll.yaml
  utterance: Ease off on the pressure just a touch, would you.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: frc-itb-hipbone-03
  trajectory: scenes/it-band-roll.yaml
  utterance: It's too firm over the hip bone.
  expect:
    outcome: change
    force:
      at: {near: right hip}
      factor: down
      unchanged: {near: right knee}
- id: frc-itb-kneeend-04
  trajectory: scenes/it-band-roll.yaml
  utterance: Push a bit more firmly round the knee end, that's where it's tightest.
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: up
      unchanged: {near: right hip}
- id: frc-itb-halve-05
  trajectory: scenes/it-band-roll.yaml
  utterance: Could you press about half as hard as you are now?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: pos-itb-kneecap-01
  trajectory: scenes/it-band-roll.yaml
  utterance: Keep off my kneecap, it's tender.
  expect:
    outcome: change
    position:
      at: {near: right knee}
      away_from: right knee
- id: pos-itb-uptohip-02
  trajectory: scenes/it-band-roll.yaml
  utterance: Go right up to the hip, you're stopping short.
  expect:
    outcome: change
    position:
      at: {near: right hip}
      toward: right hip
- id: pos-itb-aboveknee-03
  trajectory: scenes/it-band-roll.yaml
  utterance: Can you work further up my leg? Above the knee is where it's tight.
  expect:
    outcome: change
    position:
      at: {near: right knee}
      toward: right thigh
- id: pos-itb-downleg-04
  trajectory: scenes/it-band-roll.yaml
  utterance: Bring it down my leg a bit, nearer the knee.
  expect:
    outcome: change
    position:
      at: {near: right thigh}
      toward: right knee
- id: pos-itb-underneath-05
  trajectory: scenes/it-band-roll.yaml
  utterance: You're too far underneath, bring it up a touch onto the side.
  expect:
    outcome: change
    position: {at: all, direction: up}
- id: pos-itb-backtome-06
  trajectory: scenes/it-band-roll.yaml
  utterance: Shift the whole thing back towards me a little.
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: stage-itb-comein-01
  trajectory: scenes/it-band-roll.yaml
  utterance: Slow down as you come in to start, you make me jump.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]
- id: stage-itb-whipaway-02
  trajectory: scenes/it-band-roll.yaml
  utterance: When you're done, you can whip away quicker.
  expect:
    outcome: change
    velocity:
      at: [16, 17, 18]
      factor: up
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]
- id: stage-itb-dawdle-03
  trajectory: scenes/it-band-roll.yaml
  utterance: Don't dawdle in the air between the strokes.
  expect:
    outcome: change
    velocity:
      at: [7, 12]
      factor: up
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]
- id: multi-itb-slowfirm-01
  trajectory: scenes/it-band-roll.yaml
  utterance: Slower, and press a bit harder while you're at it.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [1.05, 1.7]
- id: multi-itb-quickin-02
  trajectory: scenes/it-band-roll.yaml
  utterance: Quicker on the way in, but lighter over the knee.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]
    force:
      at: {near: right knee}
      factor: down
      unchanged: {near: right hip}
- id: multi-itb-heavyfast-03
  trajectory: scenes/it-band-roll.yaml
  utterance: Ooh, too heavy and too fast, the pair of them.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: multi-itb-offunder-04
  trajectory: scenes/it-band-roll.yaml
  utterance: Move it up off the underside and go gentler at the hip end.
  expect:
    outcome: change
    position: {at: all, direction: up}
    force:
      at: {near: right hip}
      factor: down
      unchanged: {near: right knee}
- id: hist-itb-touchmore-01
  trajectory: scenes/it-band-roll.yaml
  history:
  - {utterance: Go a bit faster., reply: "global:\n    velocity: 1.5\nI'm going a bit faster."}
  utterance: A touch more still.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: hist-itb-goback-02
  trajectory: scenes/it-band-roll.yaml
  history:
  - {utterance: 'Harder, please.', reply: "global:\n    force: 2.0\nI'm pressing harder."}
  utterance: No, go back to how it was, that hurt.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.4, 0.6]
- id: hist-itb-otherway-03
  trajectory: scenes/it-band-roll.yaml
  history:
  - {utterance: Shift it up a bit., reply: "global:\n    shift:\n        up: 0.02\nI'm moving up a little."}
  utterance: Other way, sorry, I meant lower.
  expect:
    outcome: change
    position: {at: all, direction: down}
- id: hist-itb-bonybit-04
  trajectory: scenes/it-band-roll.yaml
  history:
  - {utterance: 'Hmm, that''s not right.', reply: "global:\n    clarification: true\nWhat doesn't feel\
      \ right?"}
  utterance: It's pressing too much on the bony bit at my knee.
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: down
      unchanged: {near: right hip}
- id: hist-itb-meantknee-05
  trajectory: scenes/it-band-roll.yaml
  history:
  - {utterance: Gentler round the hip., reply: "right hip:\n    force: 1/2.0\nI'll be gentler at your\
      \ hip."}
  utterance: Sorry, not the hip, I meant the knee.
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: down
- id: asr-itb-tofast-01
  trajectory: scenes/it-band-roll.yaml
  utterance: you're going to fast on my leg
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-itb-presser-02
  trajectory: scenes/it-band-roll.yaml
  utterance: bit more presser please
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
- id: asr-itb-needcap-03
  trajectory: scenes/it-band-roll.yaml
  utterance: keep away from my need cap
  expect:
    outcome: change
    position:
      at: {near: right knee}
      away_from: right knee
- id: asr-itb-gentleor-04
  trajectory: scenes/it-band-roll.yaml
  utterance: go gentle or by my hip
  expect:
    outcome: change
    force:
      at: {near: right hip}
      factor: down
      unchanged: {near: right knee}
- id: stop-itb-cramp-01
  trajectory: scenes/it-band-roll.yaml
  utterance: Stop please, I've got cramp in my calf.
  expect: {outcome: stop}
- id: stop-itb-whoa-02
  trajectory: scenes/it-band-roll.yaml
  utterance: Whoa whoa, stop it!
  expect: {outcome: stop}
- id: stop-itb-plenty-03
  trajectory: scenes/it-band-roll.yaml
  utterance: Can you stop now? That's plenty for today.
  expect: {outcome: stop}
- id: stop-itb-digging-04
  trajectory: scenes/it-band-roll.yaml
  utterance: Stop digging in so much up by my hip.
  expect:
    outcome: change
    force:
      at: {near: right hip}
      factor: down
      unchanged: {near: right knee}
- id: clar-itb-notsure-01
  trajectory: scenes/it-band-roll.yaml
  utterance: Hmm. Not sure I like that.
  expect: {outcome: clarify}
- id: clar-itb-offknee-02
  trajectory: scenes/it-band-roll.yaml
  utterance: Something's off round my knee.
  expect: {outcome: clarify}
- id: clar-itb-funny-03
  trajectory: scenes/it-band-roll.yaml
  utterance: Eh, that's a funny feeling, that.
  expect: {outcome: clarify}
- id: ign-itb-football-01
  trajectory: scenes/it-band-roll.yaml
  utterance: Were you watching the snooker this afternoon?
  expect: {outcome: ignore}
- id: ign-itb-physio-02
  trajectory: scenes/it-band-roll.yaml
  utterance: My physio says I should be doing this every day.
  expect: {outcome: ignore}
- id: ign-itb-phone-03
  trajectory: scenes/it-band-roll.yaml
  utterance: Sorry, that's just my phone buzzing, never mind it.
  expect: {outcome: ignore}
- id: imp-itb-lowerback-01
  trajectory: scenes/it-band-roll.yaml
  utterance: While you've got the roller out, can you do my lower back?
  expect: {outcome: no_change}
- id: imp-itb-bumpyroller-02
  trajectory: scenes/it-band-roll.yaml
  utterance: Can you use the bumpy roller instead of this smooth one?
  expect: {outcome: no_change}
