# cases/heldout30: held-back set, never tune on it (see README.md)
cases:
- id: vel-cb-01
  trajectory: scenes/collarbone-cream.yaml
  utterance: Could you ease off the speed a little? It feels a bit rushed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.5, 0.95]
- id: vel-cb-02
  trajectory: scenes/collarbone-cream.yaml
  utterance: You can get a wriggle on with the cream, pet, my tea's going cold.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-cb-03
  trajectory: scenes/collarbone-cream.yaml
  utterance: Much too quick for me, that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: vel-cb-04
  trajectory: scenes/collarbone-cream.yaml
  utterance: Take your time with it, there's no rush.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-cb-05
  trajectory: scenes/collarbone-cream.yaml
  utterance: Slow down round my right shoulder, would you?
  expect:
    outcome: change
    velocity:
      at:
        near: right shoulder
      factor: down
      unchanged:
        near: left shoulder
- id: frc-cb-01
  trajectory: scenes/collarbone-cream.yaml
  utterance: That's a bit heavy-handed over the bony bits.
  expect:
    outcome: change
    force:
      at: [3, 5, 9, 11]
      factor: down
- id: frc-cb-02
  trajectory: scenes/collarbone-cream.yaml
  utterance: You can rub it in properly, I won't break.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-cb-03
  trajectory: scenes/collarbone-cream.yaml
  utterance: Ow, much gentler on my left shoulder, it's my bad one.
  expect:
    outcome: change
    force:
      at:
        near: left shoulder
      factor: down
      unchanged:
        near: right shoulder
- id: frc-cb-04
  trajectory: scenes/collarbone-cream.yaml
  utterance: Press about twice as firmly.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 2.2]
- id: frc-cb-05
  trajectory: scenes/collarbone-cream.yaml
  utterance: Lighter touch on the right collarbone please, it's a bit tender.
  expect:
    outcome: change
    force:
      at:
        near: right collarbone
      factor: down
      unchanged:
        near: left shoulder
- id: pos-cb-01
  trajectory: scenes/collarbone-cream.yaml
  utterance: Could you keep a bit further from my throat?
  expect:
    outcome: change
    position:
      at:
        closest: neck
        count: 4
      away_from: neck
- id: pos-cb-02
  trajectory: scenes/collarbone-cream.yaml
  utterance: Come in nearer my neck, you're missing the inner end of the bone.
  expect:
    outcome: change
    position:
      at:
        closest: neck
        count: 4
      toward: neck
- id: pos-cb-03
  trajectory: scenes/collarbone-cream.yaml
  utterance: A smidge higher, please.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 9, 10, 11, 12]
      direction: up
- id: pos-cb-04
  trajectory: scenes/collarbone-cream.yaml
  utterance: Bit lower down, more across the top of my chest.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 9, 10, 11, 12]
      toward: chest
- id: pos-cb-05
  trajectory: scenes/collarbone-cream.yaml
  utterance: Nudge the whole thing over to my left an inch or so.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 9, 10, 11, 12]
      direction: left
- id: pos-cb-06
  trajectory: scenes/collarbone-cream.yaml
  utterance: Go further out toward my left shoulder, you're stopping short.
  expect:
    outcome: change
    position:
      at:
        near: left shoulder
      toward: left shoulder
- id: stage-cb-01
  trajectory: scenes/collarbone-cream.yaml
  utterance: Go a touch quicker when you're pulling away from me.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: up
      unchanged: [3, 4, 5, 6, 9, 10, 11, 12]
- id: stage-cb-02
  trajectory: scenes/collarbone-cream.yaml
  utterance: Slow down as you come towards me at the beginning, it makes me jump.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 9, 10, 11, 12]
- id: stage-cb-03
  trajectory: scenes/collarbone-cream.yaml
  utterance: Once you've done both sides, head back much faster, no need to dawdle.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: [1.8, 3.0]
      unchanged: [3, 4, 5, 6, 9, 10, 11, 12]
- id: multi-cb-01
  trajectory: scenes/collarbone-cream.yaml
  utterance: Slower, and not quite so firm on me either.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-cb-02
  trajectory: scenes/collarbone-cream.yaml
  utterance: Gentler on my left shoulder, but you can speed up generally.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: left shoulder
      factor: down
      unchanged:
        near: right shoulder
- id: multi-cb-03
  trajectory: scenes/collarbone-cream.yaml
  utterance: Press a bit harder and work up closer to my neck.
  expect:
    outcome: change
    force:
      at: all
      factor: up
    position:
      at:
        closest: neck
        count: 4
      toward: neck
- id: hist-cb-01
  trajectory: scenes/collarbone-cream.yaml
  history:
  - utterance: Go a little faster.
    reply: "global:\n    velocity: 1.5\nI'm going a little faster."
  utterance: Ooh yes, and a bit more on top of that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: hist-cb-02
  trajectory: scenes/collarbone-cream.yaml
  history:
  - utterance: Press harder on my right shoulder.
    reply: "right shoulder:\n    force: 2.0\nI'm pressing harder on your right shoulder."
  utterance: Hmm, no, undo that.
  expect:
    outcome: change
    force:
      at:
        near: right shoulder
      factor: [0.4, 0.7]
      unchanged:
        near: left shoulder
- id: hist-cb-03
  trajectory: scenes/collarbone-cream.yaml
  history:
  - utterance: It's not quite right on my left side.
    reply: "global:\n    clarification: true\nWhat would you like me to change on your left side?"
  utterance: Just lighter, it's pressing on the bone.
  expect:
    outcome: change
    force:
      at:
        near: left collarbone
      factor: down
- id: hist-cb-04
  trajectory: scenes/collarbone-cream.yaml
  history:
  - utterance: Move a bit more to the left.
    reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to the left."
  utterance: Oops, I got my sides muddled, the opposite way.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 9, 10, 11, 12]
      direction: right
- id: hist-cb-05
  trajectory: scenes/collarbone-cream.yaml
  history:
  - utterance: Go slower.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
  utterance: Actually that's too slow now, somewhere in between.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.8]
- id: asr-cb-01
  trajectory: scenes/collarbone-cream.yaml
  utterance: go slow were with the lotion please
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-cb-02
  trajectory: scenes/collarbone-cream.yaml
  utterance: gentle on my left caller bone please
  expect:
    outcome: change
    force:
      at:
        near: left collarbone
      factor: down
      unchanged:
        near: right shoulder
- id: asr-cb-03
  trajectory: scenes/collarbone-cream.yaml
  utterance: you can press hard or
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: asr-cb-04
  trajectory: scenes/collarbone-cream.yaml
  utterance: stay away from my next
  expect:
    outcome: change
    position:
      at:
        closest: neck
        count: 4
      away_from: neck
- id: asr-cb-05
  trajectory: scenes/collarbone-cream.yaml
  utterance: fast or on the right soldier
  expect:
    outcome: change
    velocity:
      at:
        near: right shoulder
      factor: up
      unchanged:
        near: left shoulder
- id: stop-cb-01
  trajectory: scenes/collarbone-cream.yaml
  utterance: Stop, stop, you're on the sore bit by my shoulder!
  expect:
    outcome: stop
- id: stop-cb-02
  trajectory: scenes/collarbone-cream.yaml
  utterance: Right, can you stop now please, I've had enough.
  expect:
    outcome: stop
- id: stop-cb-03
  trajectory: scenes/collarbone-cream.yaml
  utterance: Oh hang on, stop a sec.
  expect:
    outcome: stop
- id: stop-cb-04
  trajectory: scenes/collarbone-cream.yaml
  utterance: Can you stop digging in so much on the bones?
  expect:
    outcome: change
    force:
      at: [3, 5, 9, 11]
      factor: down
- id: clar-cb-01
  trajectory: scenes/collarbone-cream.yaml
  utterance: Ooh, I'm not sure I like that lotion business.
  expect:
    outcome: clarify
- id: clar-cb-02
  trajectory: scenes/collarbone-cream.yaml
  utterance: Something's off on my right side.
  expect:
    outcome: clarify
- id: clar-cb-03
  trajectory: scenes/collarbone-cream.yaml
  utterance: That feels funny.
  expect:
    outcome: clarify
- id: ign-cb-01
  trajectory: scenes/collarbone-cream.yaml
  utterance: This cream smells lovely, is it the lavender one?
  expect:
    outcome: no_change
- id: ign-cb-02
  trajectory: scenes/collarbone-cream.yaml
  utterance: My daughter's coming round later with the little one.
  expect:
    outcome: ignore
- id: ign-cb-03
  trajectory: scenes/collarbone-cream.yaml
  utterance: Is it still raining out there?
  expect:
    outcome: no_change
- id: imp-cb-01
  trajectory: scenes/collarbone-cream.yaml
  utterance: Can you do my ankles as well while you're at it?
  expect:
    outcome: no_change
- id: imp-cb-02
  trajectory: scenes/collarbone-cream.yaml
  utterance: Could you warm the cream in your hands first, it's like ice.
  expect:
    outcome: no_change
