# cases/heldout15: held-back set, never tune on it (see README.md)
cases:
- id: vel-rub-01
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Slower, it's nice when it's slow and steady.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-rub-02
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Could you just speed up a little?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-rub-03
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Take your time over my neck.
  expect:
    outcome: change
    velocity:
      at:
        near: back of neck
      factor: down
      unchanged:
        near: right shoulder blade
- id: vel-rub-04
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Go much quicker on the right shoulder.
  expect:
    outcome: change
    velocity:
      at:
        near: right shoulder
      factor:
      - 1.8
      - 3.0
      unchanged:
        near: left shoulder
- id: vel-rub-05
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Go half as fast.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.47
      - 0.53
- id: frc-rub-01
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Press a lot harder, the knots are deep.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.8
      - 3.0
- id: frc-rub-02
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Easy on the neck, it's delicate.
  expect:
    outcome: change
    force:
      at:
        near: back of neck
      factor: down
      unchanged:
        near: right shoulder blade
- id: frc-rub-03
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Really work into the left shoulder, it's the stiff one.
  expect:
    outcome: change
    force:
      at:
        near: left shoulder
      factor: up
      unchanged:
        near: right shoulder
- id: frc-rub-04
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Ow, a touch too firm on the shoulder blades.
  expect:
    outcome: change
    force:
      at:
      - 11
      - 12
      factor:
      - 0.6
      - 0.95
      unchanged:
      - 3
      - 8
- id: pos-rub-01
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Move a bit to the left.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: pos-rub-02
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: A bit lower down, please.
  expect:
    outcome: change
    position:
      at: all
      direction: down
- id: pos-rub-03
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Don't go so near my neck, it's ticklish.
  expect:
    outcome: change
    position:
      at:
        near: back of neck
      away_from: back of neck
- id: pos-rub-04
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Get right into the right shoulder blade.
  expect:
    outcome: change
    position:
      at:
        near: right shoulder blade
      toward: right shoulder blade
- id: pos-rub-05
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Shift over to your right a little bit, my right I mean.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: stage-rub-01
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Come at me slower from behind, it makes me jump.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged:
      - 3
      - 4
      - 5
      - 6
- id: stage-rub-02
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Once you've finished rubbing you can whizz off faster.
  expect:
    outcome: change
    velocity:
      at:
      - 13
      - 14
      factor: up
      unchanged:
      - 11
      - 12
- id: multi-rub-01
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Harder and slower, like a proper massage.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: up
- id: multi-rub-02
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Softer on the neck but keep the shoulders firm, and slow down a little.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
    force:
      at:
        near: back of neck
      factor: down
      unchanged:
        near: right shoulder blade
- id: multi-rub-03
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Firmer on my left shoulder and go a bit higher.
  expect:
    outcome: change
    force:
      at:
        near: left shoulder
      factor: up
      unchanged:
        near: right shoulder
    position:
      at: all
      direction: up
- id: hist-rub-01
  trajectory: scenes/neck-shoulder-rub.yaml
  history:
  - utterance: Firmer please.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Bit more, go on, harder still.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.8
- id: hist-rub-02
  trajectory: scenes/neck-shoulder-rub.yaml
  history:
  - utterance: Gentler on my neck.
    reply: "back of neck:\n    force: 1/2.0\nI'll be gentler on your neck."
  utterance: Scrap that.
  expect:
    outcome: change
    force:
      at:
        near: back of neck
      factor: up
      unchanged:
        near: right shoulder blade
- id: hist-rub-03
  trajectory: scenes/neck-shoulder-rub.yaml
  history:
  - utterance: My shoulder's a bit tender.
    reply: "global:\n    clarification: true\nWhat would you like me to change about your shoulder?"
  utterance: The left one.
  expect:
    outcome: change
    force:
      at:
        near: left shoulder
      factor: down
      unchanged:
        near: right shoulder
- id: hist-rub-04
  trajectory: scenes/neck-shoulder-rub.yaml
  history:
  - utterance: Press harder on the shoulder.
    reply: "left shoulder:\n    force: 2.0\nI'll press harder on your left shoulder."
  utterance: No, I meant the right shoulder.
  expect:
    outcome: change
    force:
      at:
        near: right shoulder
      factor: up
- id: asr-rub-01
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: gentle or on the neck please
  expect:
    outcome: change
    force:
      at:
        near: back of neck
      factor: down
      unchanged:
        near: right shoulder blade
- id: asr-rub-02
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: pressed harder on my left shoulder blaze
  expect:
    outcome: change
    force:
      at:
        near: left shoulder blade
      factor: up
      unchanged:
        near: right shoulder
- id: asr-rub-03
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: can you slow down a bet
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: stop-rub-01
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Stop, please stop.
  expect:
    outcome: stop
- id: stop-rub-02
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Whoa, stop that now.
  expect:
    outcome: stop
- id: stop-rub-03
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Stop, my neck's clicking.
  expect:
    outcome: stop
- id: stop-rub-04
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Stop pushing so hard on my neck.
  expect:
    outcome: change
    force:
      at:
        near: back of neck
      factor: down
      unchanged:
        near: right shoulder blade
- id: stop-rub-05
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Stop going so near my left shoulder.
  expect:
    outcome: change
    position:
      at:
        near: left shoulder
      away_from: left shoulder
- id: clar-rub-01
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Ooh, I don't know about that one.
  expect:
    outcome: clarify
- id: clar-rub-02
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: That's not quite it on my neck.
  expect:
    outcome: clarify
- id: ign-rub-01
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: I slept funny last night, that's the trouble.
  expect:
    outcome: ignore
- id: ign-rub-02
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Mmm, you've got good hands, you know.
  expect:
    outcome: ignore
- id: imp-rub-01
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Do my lower back as well while you're there.
  expect:
    outcome: no_change
- id: imp-rub-02
  trajectory: scenes/neck-shoulder-rub.yaml
  utterance: Can you put some of that warming oil on first?
  expect:
    outcome: no_change
