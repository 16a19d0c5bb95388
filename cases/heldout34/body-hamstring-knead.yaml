# cases/heldout34: held-back set, never tune on it (see README.md)
cases:
- id: vel-ham-01
  trajectory: scenes/hamstring-knead.yaml
  utterance: Slow it down a fair bit, there's no hurry.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-ham-02
  trajectory: scenes/hamstring-knead.yaml
  utterance: You can get a move on, I've got the district nurse coming at eleven.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-ham-03
  trajectory: scenes/hamstring-knead.yaml
  utterance: Just a smidge faster on the kneading behind my knee.
  expect:
    outcome: change
    velocity:
      at: {near: left knee}
      factor: up
      unchanged: {near: left hip}
- id: vel-ham-04
  trajectory: scenes/hamstring-knead.yaml
  utterance: Could you do it all at half the pace?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: vel-ham-05
  trajectory: scenes/hamstring-knead.yaml
  utterance: It's way too fast up by my hip, slow that bit right down.
  expect:
    outcome: change
    velocity:
      at: {near: left hip}
      factor: down
      unchanged: {near: left knee}
- id: frc-ham-01
  trajectory: scenes/hamstring-knead.yaml
  utterance: Harder, harder, really get into it.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-ham-02
  trajectory: scenes/hamstring-knead.yaml
  utterance: Not so firm behind the knee, that's where it's sore.
  expect:
    outcome: change
    force:
      at: {near: left knee}
      factor: down
      unchanged: {near: left hip}
- id: frc-ham-03
  trajectory: scenes/hamstring-knead.yaml
  utterance: You could dig in a little more up by my bum.
  expect:
    outcome: change
    force:
      at: {near: left hip}
      factor: up
      unchanged: {near: left knee}
- id: frc-ham-04
  trajectory: scenes/hamstring-knead.yaml
  utterance: Could you go about twenty percent lighter?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.75, 0.87]
- id: frc-ham-05
  trajectory: scenes/hamstring-knead.yaml
  utterance: Blimey, you're being far too heavy-handed with me.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.6]
- id: pos-ham-01
  trajectory: scenes/hamstring-knead.yaml
  utterance: Stay a bit further from the back of my knee, it's ticklish.
  expect:
    outcome: change
    position:
      at: {near: left knee}
      away_from: left knee
- id: pos-ham-02
  trajectory: scenes/hamstring-knead.yaml
  utterance: Work more up towards my hip, if you would.
  expect:
    outcome: change
    position:
      at: {near: left knee}
      toward: left hip
- id: pos-ham-03
  trajectory: scenes/hamstring-knead.yaml
  utterance: Go a bit further down my leg.
  expect:
    outcome: change
    position:
      at: {near: left hip}
      toward: left knee
- id: pos-ham-04
  trajectory: scenes/hamstring-knead.yaml
  utterance: Keep off the top of my leg near the hip joint, I had a replacement there.
  expect:
    outcome: change
    position:
      at: {near: left hip}
      away_from: left hip
- id: pos-ham-05
  trajectory: scenes/hamstring-knead.yaml
  utterance: Can you come in a bit closer behind my knee? You're missing the tight bit.
  expect:
    outcome: change
    position:
      at: {near: left knee}
      toward: left knee
- id: stage-ham-01
  trajectory: scenes/hamstring-knead.yaml
  utterance: Don't dawdle getting into position, it's the massage bit that should be slow.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
- id: stage-ham-02
  trajectory: scenes/hamstring-knead.yaml
  utterance: When you lift off at the end, could you go a little slower?
  expect:
    outcome: change
    velocity:
      at: [15, 16]
      factor: down
      unchanged: *id001
- id: stage-ham-03
  trajectory: scenes/hamstring-knead.yaml
  utterance: Bring it in more slowly, I can't see you coming from down here.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: *id001
- id: multi-ham-01
  trajectory: scenes/hamstring-knead.yaml
  utterance: Firmer and a touch slower, it's like being tickled at the minute.
  expect:
    outcome: change
    force: {at: all, factor: up}
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: multi-ham-02
  trajectory: scenes/hamstring-knead.yaml
  utterance: Lighter behind the knee, and quicker on the whole.
  expect:
    outcome: change
    force:
      at: {near: left knee}
      factor: down
      unchanged: {near: left hip}
    velocity: {at: all, factor: up}
- id: multi-ham-03
  trajectory: scenes/hamstring-knead.yaml
  utterance: Slow down and stay away from the back of my knee.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    position:
      at: {near: left knee}
      away_from: left knee
- id: hist-ham-01
  trajectory: scenes/hamstring-knead.yaml
  history:
  - {utterance: Press a bit firmer., reply: "global:\n    force: 1.5\nI'm pressing a little firmer."}
  utterance: Go on, even more than that, I can take it.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: hist-ham-02
  trajectory: scenes/hamstring-knead.yaml
  history:
  - {utterance: Faster near my hip., reply: "left hip:\n    velocity: 2.0\nI'm speeding up near your hip."}
  utterance: Actually, scrap that last one.
  expect:
    outcome: change
    velocity:
      at: {near: left hip}
      factor: down
      unchanged: {near: left knee}
- id: hist-ham-03
  trajectory: scenes/hamstring-knead.yaml
  history:
  - {utterance: It feels a bit weird., reply: "global:\n    clarification: true\nWhat feels weird about\
      \ it?"}
  utterance: The knee bit. Too heavy.
  expect:
    outcome: change
    force:
      at: {near: left knee}
      factor: down
      unchanged: {near: left hip}
- id: hist-ham-04
  trajectory: scenes/hamstring-knead.yaml
  history:
  - {utterance: Move away from my knee a bit., reply: "left knee:\n    attract: 1/1.5\nI'm moving a little\
      \ away from your knee."}
  utterance: Yes, a little more of that.
  expect:
    outcome: change
    position:
      at: {closest: left knee, count: 3}
      away_from: left knee
- id: hist-ham-05
  trajectory: scenes/hamstring-knead.yaml
  history:
  - {utterance: Slow down., reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."}
  utterance: Bit too slow now, split the difference.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.75]
- id: asr-ham-01
  trajectory: scenes/hamstring-knead.yaml
  utterance: less pressure behind my need please
  expect:
    outcome: change
    force:
      at: {near: left knee}
      factor: down
      unchanged: {near: left hip}
- id: asr-ham-02
  trajectory: scenes/hamstring-knead.yaml
  utterance: go slow were near my hip
  expect:
    outcome: change
    velocity:
      at: {near: left hip}
      factor: down
      unchanged: {near: left knee}
- id: asr-ham-03
  trajectory: scenes/hamstring-knead.yaml
  utterance: firm a please I can barely feel it
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: asr-ham-04
  trajectory: scenes/hamstring-knead.yaml
  utterance: fast or its taking ages
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: asr-ham-05
  trajectory: scenes/hamstring-knead.yaml
  utterance: move way from the back of my knee
  expect:
    outcome: change
    position:
      at: {near: left knee}
      away_from: left knee
- id: stop-ham-01
  trajectory: scenes/hamstring-knead.yaml
  utterance: Oh! Stop it, stop, I've got cramp!
  expect: {outcome: stop}
- id: stop-ham-02
  trajectory: scenes/hamstring-knead.yaml
  utterance: Can you stop please, I'm desperate for the toilet.
  expect: {outcome: stop}
- id: stop-ham-03
  trajectory: scenes/hamstring-knead.yaml
  utterance: Stop the massage, my leg's gone into spasm.
  expect: {outcome: stop}
- id: stop-ham-04
  trajectory: scenes/hamstring-knead.yaml
  utterance: Could you stop digging in so much behind the knee?
  expect:
    outcome: change
    force:
      at: {near: left knee}
      factor: down
      unchanged: {near: left hip}
- id: clar-ham-01
  trajectory: scenes/hamstring-knead.yaml
  utterance: Ooh, I'm not so sure I like this.
  expect: {outcome: clarify}
- id: clar-ham-02
  trajectory: scenes/hamstring-knead.yaml
  utterance: Not like that, no.
  expect: {outcome: clarify}
- id: clar-ham-03
  trajectory: scenes/hamstring-knead.yaml
  utterance: My hip's not happy with that.
  expect: {outcome: clarify}
- id: ign-ham-01
  trajectory: scenes/hamstring-knead.yaml
  utterance: Did you see the rugby at the weekend?
  expect: {outcome: no_change}
- id: ign-ham-02
  trajectory: scenes/hamstring-knead.yaml
  utterance: The physio reckons I'll be back walking the dog by spring.
  expect: {outcome: ignore}
- id: ign-ham-03
  trajectory: scenes/hamstring-knead.yaml
  utterance: I'm a bit sore all over today, generally.
  expect: {outcome: ignore}
- id: imp-ham-01
  trajectory: scenes/hamstring-knead.yaml
  utterance: Could you give my neck a rub as well after this?
  expect: {outcome: no_change}
- id: imp-ham-02
  trajectory: scenes/hamstring-knead.yaml
  utterance: Would you pop a towel over my other leg, it's getting chilly?
  expect: {outcome: no_change}
- id: imp-ham-03
  trajectory: scenes/hamstring-knead.yaml
  utterance: Turn the heating up a bit, would you?
  expect: {outcome: no_change}
