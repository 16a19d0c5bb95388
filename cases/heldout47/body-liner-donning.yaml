# cases/heldout47: held-back set, never tune on it (see README.md)
cases:
- id: vel-lnr-touch-slower-01
  trajectory: scenes/liner-donning.yaml
  utterance: Can you go a touch slower? I don't want it pinching.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: vel-lnr-quicker-02
  trajectory: scenes/liner-donning.yaml
  utterance: You're being ever so careful, you can go quicker than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-lnr-knee-slow-03
  trajectory: scenes/liner-donning.yaml
  utterance: Slower over the knee, it bunches up there.
  expect:
    outcome: change
    velocity:
      at: {near: left knee}
      factor: down
      unchanged: {near: left stump}
- id: vel-lnr-smoothing-04
  trajectory: scenes/liner-donning.yaml
  utterance: Do the smoothing twice as fast, the rolling-on part's fine as it is.
  expect:
    outcome: change
    velocity:
      at: [8, 9, 10, 13, 14, 15]
      factor: [1.9, 2.1]
      unchanged: [3, 4, 5]
- id: frc-lnr-end-more-01
  trajectory: scenes/liner-donning.yaml
  utterance: A bit more pressure on the end, it's not seating properly.
  expect:
    outcome: change
    force:
      at: {near: left stump}
      factor: [1.05, 1.8]
      unchanged: {near: left thigh}
- id: frc-lnr-thigh-ease-02
  trajectory: scenes/liner-donning.yaml
  utterance: Ease off on my thigh, it's dragging the skin.
  expect:
    outcome: change
    force:
      at: {near: left thigh}
      factor: down
      unchanged: {near: left knee}
- id: frc-lnr-rough-03
  trajectory: scenes/liner-donning.yaml
  utterance: Not so rough with me.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-lnr-lot-firmer-04
  trajectory: scenes/liner-donning.yaml
  utterance: You can be a lot firmer, these liners are tough as old boots.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
- id: frc-lnr-kneecap-05
  trajectory: scenes/liner-donning.yaml
  utterance: Less pressure round my kneecap, I had it operated on.
  expect:
    outcome: change
    force:
      at: {near: left knee}
      factor: down
      unchanged: {near: left stump}
- id: pos-lnr-up-thigh-01
  trajectory: scenes/liner-donning.yaml
  utterance: Take the top of it a little further up my thigh.
  expect:
    outcome: change
    position:
      at: {near: left thigh}
      toward: left hip
- id: pos-lnr-knee-room-02
  trajectory: scenes/liner-donning.yaml
  utterance: You're coming in a bit close to my knee, give it some room.
  expect:
    outcome: change
    position:
      at: {near: left knee}
      away_from: left knee
- id: pos-lnr-tip-03
  trajectory: scenes/liner-donning.yaml
  utterance: Get closer to the end of my stump at the start, you're missing the tip.
  expect:
    outcome: change
    position:
      at: {near: left stump}
      toward: left stump
- id: pos-lnr-lower-knee-04
  trajectory: scenes/liner-donning.yaml
  utterance: Go a bit lower down from the knee, you're too high up on it.
  expect:
    outcome: change
    position:
      at: {near: left knee}
      toward: left stump
- id: pos-lnr-scar-away-05
  trajectory: scenes/liner-donning.yaml
  utterance: Keep a bit further away from the end of my stump, the scar's still sensitive.
  expect:
    outcome: change
    position:
      at: {near: left stump}
      away_from: left stump
- id: pos-lnr-higher-leg-06
  trajectory: scenes/liner-donning.yaml
  utterance: Come a bit higher up my leg when you get to the knee.
  expect:
    outcome: change
    position:
      at: {near: left knee}
      toward: left thigh
- id: stage-lnr-first-in-01
  trajectory: scenes/liner-donning.yaml
  utterance: When you first come at me, slow right down so I can see what you're doing.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]
- id: stage-lnr-whizz-off-02
  trajectory: scenes/liner-donning.yaml
  utterance: Once you're finished you can whizz off a bit quicker.
  expect:
    outcome: change
    velocity:
      at: [16, 17, 18]
      factor: up
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]
- id: stage-lnr-backing-away-03
  trajectory: scenes/liner-donning.yaml
  utterance: Take your time backing away afterwards, I get a bit wobbly.
  expect:
    outcome: change
    velocity:
      at: [16, 17, 18]
      factor: down
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]
- id: stage-lnr-towards-04
  trajectory: scenes/liner-donning.yaml
  utterance: Coming towards me, could you be a little bit quicker?
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: [1.05, 1.8]
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]
- id: multi-lnr-slower-gentler-01
  trajectory: scenes/liner-donning.yaml
  utterance: Slower and gentler please, it's only my second time with this liner.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-lnr-end-knee-02
  trajectory: scenes/liner-donning.yaml
  utterance: Firmer on the end, but take it slower over the knee.
  expect:
    outcome: change
    force:
      at: {near: left stump}
      factor: up
      unchanged: {near: left thigh}
    velocity:
      at: {near: left knee}
      factor: down
      unchanged: {near: left stump}
- id: multi-lnr-speed-thigh-03
  trajectory: scenes/liner-donning.yaml
  utterance: Speed up a little and stay closer to my thigh at the top.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
    position:
      at: {near: left thigh}
      toward: left thigh
- id: hist-lnr-harder-still-01
  trajectory: scenes/liner-donning.yaml
  history:
  - utterance: Press a bit harder.
    reply: "global:\n    force: 1.5\nI'm pressing a little harder."
  utterance: Harder still.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: hist-lnr-undo-02
  trajectory: scenes/liner-donning.yaml
  history:
  - utterance: Slow down around my knee.
    reply: "left knee:\n    velocity: 1/2.0\nI'm slowing down around your knee."
  utterance: Undo that last one, it was nicer before.
  expect:
    outcome: change
    velocity:
      at: {near: left knee}
      factor: up
      unchanged: {near: left stump}
- id: hist-lnr-other-way-03
  trajectory: scenes/liner-donning.yaml
  history:
  - utterance: Move away from the end of my stump a bit.
    reply: "left stump:\n    attract: 1/1.5\nI'm keeping a little further from the end of your stump."
  utterance: No, the other way, closer.
  expect:
    outcome: change
    position:
      at: {near: left stump}
      toward: left stump
- id: hist-lnr-clarify-answer-04
  trajectory: scenes/liner-donning.yaml
  history:
  - utterance: Ugh, that's not right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Less squeezing up at the thigh.
  expect:
    outcome: change
    force:
      at: {near: left thigh}
      factor: down
      unchanged: {near: left knee}
- id: hist-lnr-less-than-that-05
  trajectory: scenes/liner-donning.yaml
  history:
  - utterance: Go a bit faster.
    reply: "global:\n    velocity: 1.5\nI'm going a little faster."
  utterance: Bit less than that, actually.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: asr-lnr-need-01
  trajectory: scenes/liner-donning.yaml
  utterance: slow down round the need please
  expect:
    outcome: change
    velocity:
      at: {near: left knee}
      factor: down
      unchanged: {near: left stump}
- id: asr-lnr-stump-and-02
  trajectory: scenes/liner-donning.yaml
  utterance: less pressure on the stump and please
  expect:
    outcome: change
    force:
      at: {near: left stump}
      factor: down
      unchanged: {near: left thigh}
- id: asr-lnr-fast-or-03
  trajectory: scenes/liner-donning.yaml
  utterance: could you go a little bit fast or than this
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: asr-lnr-thai-04
  trajectory: scenes/liner-donning.yaml
  utterance: be gentler on my thai
  expect:
    outcome: change
    force:
      at: {near: left thigh}
      factor: down
      unchanged: {near: left knee}
- id: asr-lnr-stamp-05
  trajectory: scenes/liner-donning.yaml
  utterance: move away from the end of my stamp
  expect:
    outcome: change
    position:
      at: {near: left stump}
      away_from: left stump
- id: stop-lnr-hairs-01
  trajectory: scenes/liner-donning.yaml
  utterance: Stop! It's caught the hairs on my leg.
  expect:
    outcome: stop
- id: stop-lnr-check-02
  trajectory: scenes/liner-donning.yaml
  utterance: Hang on, please stop, I need to check the liner's on straight.
  expect:
    outcome: stop
- id: stop-lnr-throbbing-03
  trajectory: scenes/liner-donning.yaml
  utterance: Stop for now, love, my stump's throbbing.
  expect:
    outcome: stop
- id: stop-lnr-not-a-stop-04
  trajectory: scenes/liner-donning.yaml
  utterance: Stop rolling it up so high, it only needs to come just over my knee.
  expect:
    outcome: change
    position:
      at: {near: left thigh}
      toward: left knee
- id: clar-lnr-not-right-01
  trajectory: scenes/liner-donning.yaml
  utterance: Something's not right there.
  expect:
    outcome: clarify
- id: clar-lnr-knee-odd-02
  trajectory: scenes/liner-donning.yaml
  utterance: Hmm, that's odd on my knee.
  expect:
    outcome: clarify
- id: clar-lnr-dont-like-03
  trajectory: scenes/liner-donning.yaml
  utterance: Oh, I don't like the feel of that one bit.
  expect:
    outcome: clarify
- id: ign-lnr-motorbike-01
  trajectory: scenes/liner-donning.yaml
  utterance: I lost this leg in a motorbike accident back in 2019.
  expect:
    outcome: ignore
- id: ign-lnr-prosthetist-02
  trajectory: scenes/liner-donning.yaml
  utterance: My prosthetist reckons I should be doing this myself by now.
  expect:
    outcome: ignore
- id: ign-lnr-raining-03
  trajectory: scenes/liner-donning.yaml
  utterance: Is it still chucking it down outside?
  expect:
    outcome: no_change
- id: imp-lnr-whole-leg-01
  trajectory: scenes/liner-donning.yaml
  utterance: Can you put the actual leg on for me after?
  expect:
    outcome: no_change
- id: imp-lnr-right-foot-02
  trajectory: scenes/liner-donning.yaml
  utterance: Could you do my right foot instead?
  expect:
    outcome: no_change
