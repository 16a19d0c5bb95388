# cases/heldout48: held-back set, never tune on it (see README.md)
cases:
- id: vel-elb-slow-touch
  trajectory: scenes/elbow-graze.yaml
  utterance: Could you slow down a touch, love? I'm a bit nervous.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.5, 0.95]
- id: vel-elb-get-a-move-on
  trajectory: scenes/elbow-graze.yaml
  utterance: Come on, get a wriggle on, my programme starts at two.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-elb-far-too-quick
  trajectory: scenes/elbow-graze.yaml
  utterance: Goodness, that's far too quick. Much slower, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.6]
- id: vel-elb-nice-and-slow-elbow
  trajectory: scenes/elbow-graze.yaml
  utterance: Take it nice and slow around the elbow itself.
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: vel-elb-half-speed
  trajectory: scenes/elbow-graze.yaml
  utterance: Try going half the speed you are now.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.47, 0.53]
- id: frc-elb-sore-lighter
  trajectory: scenes/elbow-graze.yaml
  utterance: Ooh, that's sore. Lighter, please.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-elb-scrub-wrist
  trajectory: scenes/elbow-graze.yaml
  utterance: You can scrub a little firmer on the wrist, it's just dried blood there.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: [1.05, 1.8]
      unchanged: [3, 4, 6, 7]
- id: frc-elb-barely-touch
  trajectory: scenes/elbow-graze.yaml
  utterance: Barely touch the elbow, it's really raw.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: frc-elb-hardly-touching
  trajectory: scenes/elbow-graze.yaml
  utterance: You're hardly touching it, push a bit more.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: up
- id: frc-elb-halve
  trajectory: scenes/elbow-graze.yaml
  utterance: Could you halve how hard you're pressing, pet?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: pos-elb-missing-graze
  trajectory: scenes/elbow-graze.yaml
  utterance: You keep missing the graze, get right in on my elbow.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left elbow
- id: pos-elb-mind-drip
  trajectory: scenes/elbow-graze.yaml
  utterance: Mind the drip in my wrist, keep a bit further off it.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-elb-higher-past-elbow
  trajectory: scenes/elbow-graze.yaml
  utterance: Could you go a bit higher up my arm, past the elbow? There's another scrape there.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left shoulder
- id: pos-elb-down-to-hand
  trajectory: scenes/elbow-graze.yaml
  utterance: Come further down my arm, towards my hand.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left wrist
- id: pos-elb-bony-point
  trajectory: scenes/elbow-graze.yaml
  utterance: Keep off the bony point of my elbow a little, it's tender.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      away_from: left elbow
- id: pos-elb-closer-wrist
  trajectory: scenes/elbow-graze.yaml
  utterance: Get a bit closer to my wrist, there's still some dried blood.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left wrist
- id: stage-elb-made-me-jump
  trajectory: scenes/elbow-graze.yaml
  utterance: Come in a little slower at the beginning, you made me jump.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 6, 7, 9, 10, 11]
- id: stage-elb-whizz-off
  trajectory: scenes/elbow-graze.yaml
  utterance: After the last wipe, feel free to whizz back out of the way faster.
  expect:
    outcome: change
    velocity:
      at: [12, 13]
      factor: up
      unchanged: [3, 4, 6, 7, 9, 10, 11]
- id: stage-elb-on-my-skin
  trajectory: scenes/elbow-graze.yaml
  utterance: While you're actually on my skin, go slower; the rest is fine.
  expect:
    outcome: change
    velocity:
      at: [3, 4, 6, 7, 9, 10, 11]
      factor: down
      unchanged: [1, 13]
- id: multi-elb-slower-heavy-handed
  trajectory: scenes/elbow-graze.yaml
  utterance: Slower, and not so heavy-handed on the elbow.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: multi-elb-quicker-firmer
  trajectory: scenes/elbow-graze.yaml
  utterance: Bit quicker and a bit firmer, you're fine.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
    force:
      at: all
      factor: [1.05, 1.8]
- id: multi-elb-ease-wrist-further
  trajectory: scenes/elbow-graze.yaml
  utterance: Ease off on the wrist and keep a little further from it.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: [3, 4, 6, 7]
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: multi-elb-gentler-closer-elbow
  trajectory: scenes/elbow-graze.yaml
  utterance: Gentler all round, and come closer in on the elbow.
  expect:
    outcome: change
    force: {at: all, factor: down}
    position:
      at: {near: left elbow}
      toward: left elbow
- id: hist-elb-more-slowing
  trajectory: scenes/elbow-graze.yaml
  history:
  - {utterance: Go a little slower., reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."}
  utterance: A wee bit more than that, hen.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.5, 0.95]
- id: hist-elb-meant-wrist
  trajectory: scenes/elbow-graze.yaml
  history:
  - {utterance: Softer on my elbow., reply: "left elbow:\n    force: 1/2.0\nI'll be gentler at your elbow."}
  utterance: No, sorry, I meant my wrist, the elbow's fine.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
- id: hist-elb-answer-rushed
  trajectory: scenes/elbow-graze.yaml
  history:
  - {utterance: 'Hmm, I''m not sure about that.', reply: "global:\n    clarification: true\nWhat would\
      \ you like me to change?"}
  utterance: It's all a bit rushed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.4, 0.95]
- id: hist-elb-put-back-pressure
  trajectory: scenes/elbow-graze.yaml
  history:
  - {utterance: Press a bit harder., reply: "global:\n    force: 1.5\nI'm pressing a little harder."}
  utterance: Hmm, no, that's worse, go back to how you had it.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.5, 0.85]
- id: asr-elb-speed-of
  trajectory: scenes/elbow-graze.yaml
  utterance: speed of a bit its fine
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: asr-elb-rest-wrist
  trajectory: scenes/elbow-graze.yaml
  utterance: be lighter on my rest please
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: [3, 4, 6, 7]
- id: asr-elb-soldier
  trajectory: scenes/elbow-graze.yaml
  utterance: move up towards my soldier
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left shoulder
- id: asr-elb-slowdown-your
  trajectory: scenes/elbow-graze.yaml
  utterance: slowdown your going to fast
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-elb-firm-or-wrist
  trajectory: scenes/elbow-graze.yaml
  utterance: a bit firm or round the wrist
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: [1.05, 1.8]
      unchanged: [3, 4, 6, 7]
- id: stop-elb-stings
  trajectory: scenes/elbow-graze.yaml
  utterance: Stop, stop, the salt water really stings!
  expect: {outcome: stop}
- id: stop-elb-blow-nose
  trajectory: scenes/elbow-graze.yaml
  utterance: Can you stop for a moment? I need to blow my nose.
  expect: {outcome: stop}
- id: stop-elb-ow-ow
  trajectory: scenes/elbow-graze.yaml
  utterance: Ow, ow, stop that!
  expect: {outcome: stop}
- id: stop-elb-not-stop-pressing
  trajectory: scenes/elbow-graze.yaml
  utterance: Stop pressing on my elbow so hard.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: clar-elb-nurse
  trajectory: scenes/elbow-graze.yaml
  utterance: Hmm, the nurse at the surgery never did it like that.
  expect: {outcome: clarify}
- id: clar-elb-off-elbow
  trajectory: scenes/elbow-graze.yaml
  utterance: Something about my elbow feels a bit off now.
  expect: {outcome: clarify}
- id: clar-elb-not-keen
  trajectory: scenes/elbow-graze.yaml
  utterance: Ooh, I'm not too keen on that, whatever that was.
  expect: {outcome: clarify}
- id: ign-elb-cat
  trajectory: scenes/elbow-graze.yaml
  utterance: I got this tripping over the cat, would you believe.
  expect: {outcome: ignore}
- id: ign-elb-daughter
  trajectory: scenes/elbow-graze.yaml
  utterance: My daughter's popping in after lunch.
  expect: {outcome: ignore}
- id: ign-elb-salt-water
  trajectory: scenes/elbow-graze.yaml
  utterance: Is that salt water you're using?
  expect: {outcome: no_change}
- id: imp-elb-warmer-water
  trajectory: scenes/elbow-graze.yaml
  utterance: Could you use warmer water? That's freezing.
  expect: {outcome: no_change}
- id: imp-elb-knee-next
  trajectory: scenes/elbow-graze.yaml
  utterance: Do my knee next, it's scraped as well.
  expect: {outcome: no_change}
