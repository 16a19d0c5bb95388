# cases/heldout3: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-quicker-overall
  trajectory: bathing
  utterance: Could you go a touch quicker overall?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: vel-bath-crawl
  trajectory: bathing
  utterance: Goodness, you're crawling along. Speed it up.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-bath-half-speed
  trajectory: bathing
  utterance: Go at half the speed, if you would be so kind.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: vel-bath-slow-elbow
  trajectory: bathing
  utterance: Ease up on the speed around the elbow.
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: frc-bath-scrub-harder
  trajectory: bathing
  utterance: Scrub a bit harder, I won't break.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.1, 2.0]
- id: frc-bath-lighter
  trajectory: bathing
  utterance: Lighter touch, please.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-bath-firm-wrist
  trajectory: bathing
  utterance: Press more firmly on the wrist.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: up
      unchanged: {near: left elbow}
- id: frc-bath-gentle-elbow
  trajectory: bathing
  utterance: My elbow is tender, don't press so hard there.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: pos-bath-away-wrist
  trajectory: bathing
  utterance: Keep your distance from my wrist, it's sore.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-bath-hug-elbow
  trajectory: bathing
  utterance: Stay closer to my elbow when you get there.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left elbow
- id: stage-bath-approach-faster
  trajectory: bathing
  utterance: On your way over to me at the start, you can go quicker.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: &id001 [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-bath-leave-slower
  trajectory: bathing
  utterance: When you leave at the end, slowly please.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: down
      unchanged: *id001
- id: stage-bath-leave-brisk
  trajectory: bathing
  utterance: Going back home at the very end, a little brisker.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: [1.05, 1.8]
      unchanged: *id001
- id: multi-bath-slow-gentle
  trajectory: bathing
  utterance: Slower and gentler, please.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: multi-bath-fast-soft-elbow
  trajectory: bathing
  utterance: Go faster overall, but softer on my elbow.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: multi-bath-wrist-firm-elbow-light
  trajectory: bathing
  utterance: Firmer on the wrist and lighter on the elbow.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: up
- id: hist-bath-tiny-more
  trajectory: bathing
  history:
  - {utterance: Go faster., reply: "global:\n    velocity: 2.0\nI'm going twice as fast."}
  utterance: A tiny bit more.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: hist-bath-less-wrist
  trajectory: bathing
  history:
  - {utterance: Gentler on my wrist., reply: "left wrist:\n    force: 1/2.0\nI'll be gentler on your wrist."}
  utterance: Even less than that, please.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: hist-bath-undo-slow
  trajectory: bathing
  history:
  - {utterance: Slow down., reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."}
  utterance: Undo that, it was better before.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 2.2]
- id: hist-bath-answer-elbow
  trajectory: bathing
  history:
  - {utterance: Something's off with my elbow., reply: "global:\n    clarification: true\nWhat feels off around your elbow?"}
  utterance: It's pressing too hard there.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: hist-bath-forget
  trajectory: bathing
  history:
  - {utterance: Go slower near my wrist., reply: "left wrist:\n    velocity: 1/2.0\nI'll move more slowly near your wrist."}
  utterance: Never mind what I said a moment ago.
  expect:
    outcome: change
    velocity:
      at: {near: left wrist}
      factor: up
      unchanged: {near: left elbow}
- id: hist-bath-answer-wrist-speed
  trajectory: bathing
  history:
  - {utterance: My wrist feels funny., reply: "global:\n    clarification: true\nWhat feels funny about your wrist?"}
  utterance: Just slow down around it.
  expect:
    outcome: change
    velocity:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: asr-bath-fast-or
  trajectory: bathing
  utterance: Can you go fast or please.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: asr-bath-jen-tell
  trajectory: bathing
  utterance: Be more jen tell with me.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: asr-bath-elbo
  trajectory: bathing
  utterance: Less pressure on the elbo.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: stop-bath-plain
  trajectory: bathing
  utterance: Whoa, stop!
  expect: {outcome: stop}
- id: stop-bath-please-now
  trajectory: bathing
  utterance: Please stop right now.
  expect: {outcome: stop}
- id: stop-bath-i-said
  trajectory: bathing
  utterance: I said stop.
  expect: {outcome: stop}
- id: stop-bath-not-rough
  trajectory: bathing
  utterance: Stop being so rough with me.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: stop-bath-dont-stop
  trajectory: bathing
  utterance: Don't stop, you're doing fine.
  expect: {outcome: no_change}
- id: clar-bath-not-right
  trajectory: bathing
  utterance: Hmm, that's not quite right.
  expect: {outcome: clarify}
- id: clar-bath-wrist-wrong
  trajectory: bathing
  utterance: Something is wrong with my wrist.
  expect: {outcome: clarify}
- id: ign-bath-granddaughter
  trajectory: bathing
  utterance: My granddaughter visits on Sundays.
  expect: {outcome: ignore}
- id: ign-bath-nurse
  trajectory: bathing
  utterance: Tell the nurse I'll be ready at noon.
  expect: {outcome: no_change}
- id: imp-bath-warmer
  trajectory: bathing
  utterance: Make the water a bit warmer.
  expect: {outcome: no_change}
- id: imp-bath-knee
  trajectory: bathing
  utterance: Be gentler on my knee.
  expect: {outcome: no_change}
