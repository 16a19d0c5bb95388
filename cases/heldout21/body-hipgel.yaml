# cases/heldout21: held-back set, never tune on it (see README.md)
cases:
- id: vel-hipgel-rushing-01
  trajectory: scenes/hipgel.yaml
  utterance: You're rushing the gel, dear, slow down.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-hipgel-slightly-02
  trajectory: scenes/hipgel.yaml
  utterance: Could you rub just slightly faster?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-hipgel-loads-03
  trajectory: scenes/hipgel.yaml
  utterance: Honestly, you could go loads quicker, I'm not made of glass.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: vel-hipgel-third-04
  trajectory: scenes/hipgel.yaml
  utterance: Rub about a third slower than you are now.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.72]
- id: vel-hipgel-joint-05
  trajectory: scenes/hipgel.yaml
  utterance: Nice and slow over the hip joint, please.
  expect:
    outcome: change
    velocity:
      at: {near: right hip}
      factor: down
      unchanged: {near: right knee}
- id: frc-hipgel-workin-01
  trajectory: scenes/hipgel.yaml
  utterance: Rub it in harder, it needs working in.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-hipgel-roughthigh-02
  trajectory: scenes/hipgel.yaml
  utterance: Ooh, that's too rough on the thigh.
  expect:
    outcome: change
    force:
      at: {near: right thigh}
      factor: down
      unchanged: {near: right hip}
- id: frc-hipgel-twice-03
  trajectory: scenes/hipgel.yaml
  utterance: Twice as firm with the gel, if you would.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.85, 2.15]
- id: frc-hipgel-tiny-04
  trajectory: scenes/hipgel.yaml
  utterance: Only a tiny bit softer, it's nearly right.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: frc-hipgel-bony-05
  trajectory: scenes/hipgel.yaml
  utterance: Press a bit harder on the bony bit of my hip.
  expect:
    outcome: change
    force:
      at: {near: right hip}
      factor: up
      unchanged: {near: right knee}
- id: pos-hipgel-lower-01
  trajectory: scenes/hipgel.yaml
  utterance: Work a bit lower down, toward my knee.
  expect:
    outcome: change
    position:
      at: {near: right hip}
      toward: right knee
- id: pos-hipgel-badknee-02
  trajectory: scenes/hipgel.yaml
  utterance: Keep away from my knee, it's my bad one.
  expect:
    outcome: change
    position:
      at: {near: right knee}
      away_from: right knee
- id: pos-hipgel-lowerback-03
  trajectory: scenes/hipgel.yaml
  utterance: Come round a bit more towards my lower back.
  expect:
    outcome: change
    position:
      at: {near: right hip}
      toward: lower back
- id: pos-hipgel-drifting-04
  trajectory: scenes/hipgel.yaml
  utterance: You're drifting off the hip, stay on it.
  expect:
    outcome: change
    position:
      at: {near: right hip}
      toward: right hip
- id: pos-hipgel-upleg-05
  trajectory: scenes/hipgel.yaml
  utterance: Further up my leg, you're nearly on my knee.
  expect:
    outcome: change
    position:
      at: {near: right knee}
      toward: right thigh
- id: stage-hipgel-comeover-01
  trajectory: scenes/hipgel.yaml
  utterance: Slow down as you come over to me, it makes me jump.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 9, 10, 11]
- id: stage-hipgel-whizz-02
  trajectory: scenes/hipgel.yaml
  utterance: Once you've finished, you can whizz back to where you started.
  expect:
    outcome: change
    velocity:
      at: [12, 13, 14]
      factor: up
      unchanged: [3, 4, 5, 6, 9, 10, 11]
- id: stage-hipgel-bedside-03
  trajectory: scenes/hipgel.yaml
  utterance: Take it steady going away at the end, you might knock the bedside table.
  expect:
    outcome: change
    velocity:
      at: [12, 13, 14]
      factor: down
      unchanged: [3, 4, 5, 6, 9, 10, 11]
- id: multi-hipgel-kneeboth-01
  trajectory: scenes/hipgel.yaml
  utterance: Gentler and slower round my knee, please.
  expect:
    outcome: change
    velocity:
      at: {near: right knee}
      factor: down
      unchanged: {near: right hip}
    force:
      at: {near: right knee}
      factor: down
      unchanged: {near: right hip}
- id: multi-hipgel-fasterhip-02
  trajectory: scenes/hipgel.yaml
  utterance: Go a little faster, and press harder on the hip.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force:
      at: {near: right hip}
      factor: up
      unchanged: {near: right knee}
- id: multi-hipgel-inthenfirm-03
  trajectory: scenes/hipgel.yaml
  utterance: Slower coming in, then firmer once you're on me.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 9, 10, 11]
    force: {at: all, factor: up}
- id: multi-hipgel-lessknee-04
  trajectory: scenes/hipgel.yaml
  utterance: Less pressure all round, and don't go so near my knee.
  expect:
    outcome: change
    force: {at: all, factor: down}
    position:
      at: {near: right knee}
      away_from: right knee
- id: hist-hipgel-bitmore-01
  trajectory: scenes/hipgel.yaml
  history:
  - {utterance: Firmer on my hip., reply: "right hip:\n    force: 2.0\nI'm pressing harder at your hip."}
  utterance: Go on, a bit more than that, love.
  expect:
    outcome: change
    force:
      at: {near: right hip}
      factor: up
      unchanged: {near: right knee}
- id: hist-hipgel-undo-02
  trajectory: scenes/hipgel.yaml
  history:
  - {utterance: Slow down., reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."}
  utterance: Undo that, it's dragging now.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.7, 2.3]
- id: hist-hipgel-answer-03
  trajectory: scenes/hipgel.yaml
  history:
  - {utterance: 'Ooh, my thigh doesn''t like that.', reply: "global:\n    clarification: true\nWhat would\
      \ you like me to change around your thigh?"}
  utterance: Just slow down over that bit.
  expect:
    outcome: change
    velocity:
      at: {near: right thigh}
      factor: down
      unchanged: {near: right hip}
- id: hist-hipgel-meantthigh-04
  trajectory: scenes/hipgel.yaml
  history:
  - {utterance: Gentler on my knee., reply: "right knee:\n    force: 1/2.0\nI'll be gentler at your knee."}
  utterance: Sorry, I meant my thigh, not the knee.
  expect:
    outcome: change
    force:
      at: {near: right thigh}
      factor: down
- id: hist-hipgel-samein-05
  trajectory: scenes/hipgel.yaml
  history:
  - {utterance: Faster on the way back., reply: "waypoint 12:\n    velocity: 2.0\nwaypoint 13:\n    velocity:\
      \ 2.0\nwaypoint 14:\n    velocity: 2.0\nI'll go faster on the way back."}
  utterance: Same when you're coming in, please.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: [3, 4, 5, 6, 9, 10, 11]
- id: asr-hipgel-hardor-01
  trajectory: scenes/hipgel.yaml
  utterance: rub hard or on my thigh
  expect:
    outcome: change
    force:
      at: {near: right thigh}
      factor: up
      unchanged: {near: right hip}
- id: asr-hipgel-need-02
  trajectory: scenes/hipgel.yaml
  utterance: slow down near the need
  expect:
    outcome: change
    velocity:
      at: {near: right knee}
      factor: down
      unchanged: {near: right hip}
- id: asr-hipgel-precious-03
  trajectory: scenes/hipgel.yaml
  utterance: less precious on my hip please
  expect:
    outcome: change
    force:
      at: {near: right hip}
      factor: down
      unchanged: {near: right knee}
- id: asr-hipgel-slowa-04
  trajectory: scenes/hipgel.yaml
  utterance: could you go a little slow a please
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: asr-hipgel-niece-05
  trajectory: scenes/hipgel.yaml
  utterance: stay away from my niece it hurts
  expect:
    outcome: change
    position:
      at: {near: right knee}
      away_from: right knee
- id: stop-hipgel-hurts-01
  trajectory: scenes/hipgel.yaml
  utterance: Stop, stop, that really hurts my hip!
  expect: {outcome: stop}
- id: stop-hipgel-loo-02
  trajectory: scenes/hipgel.yaml
  utterance: please stop now i need the loo
  expect: {outcome: stop}
- id: stop-hipgel-rightup-03
  trajectory: scenes/hipgel.yaml
  utterance: Could you stop going right up to my knee every time?
  expect:
    outcome: change
    position:
      at: {near: right knee}
      away_from: right knee
- id: stop-hipgel-bruise-04
  trajectory: scenes/hipgel.yaml
  utterance: Stop rubbing so hard, you'll bruise me.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: stop-hipgel-dontdare-05
  trajectory: scenes/hipgel.yaml
  utterance: Don't you dare stop, that's lovely.
  expect: {outcome: no_change}
- id: clar-hipgel-notquite-01
  trajectory: scenes/hipgel.yaml
  utterance: Something's not quite right with how you're doing the gel.
  expect: {outcome: clarify}
- id: clar-hipgel-strangehip-02
  trajectory: scenes/hipgel.yaml
  utterance: Mm, my hip feels a bit strange with that.
  expect: {outcome: clarify}
- id: clar-hipgel-differently-03
  trajectory: scenes/hipgel.yaml
  utterance: Could you do it a different way, pet?
  expect: {outcome: clarify}
- id: ign-hipgel-physio-01
  trajectory: scenes/hipgel.yaml
  utterance: The physio said I should be walking better by Christmas.
  expect: {outcome: ignore}
- id: ign-hipgel-shed-02
  trajectory: scenes/hipgel.yaml
  utterance: Ooh, that gel smells like my grandad's shed.
  expect: {outcome: ignore}
- id: imp-hipgel-warm-01
  trajectory: scenes/hipgel.yaml
  utterance: Can you warm the gel up a bit first?
  expect: {outcome: no_change}
- id: imp-hipgel-shoulder-02
  trajectory: scenes/hipgel.yaml
  utterance: While you're there, do my left shoulder as well.
  expect: {outcome: no_change}
