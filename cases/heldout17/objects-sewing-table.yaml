# cases/heldout17: held-back set, never tune on it (see README.md)
cases:
- id: obj-sew-vel-01
  trajectory: scenes/sewing-table.yaml
  utterance: Could you speed it up a touch? We'll be here till teatime at this rate.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-sew-vel-02
  trajectory: scenes/sewing-table.yaml
  utterance: Whoa, slow right down, that's far too quick for my liking.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: obj-sew-vel-03
  trajectory: scenes/sewing-table.yaml
  utterance: Go easy round the sewing machine, take your time there.
  expect:
    outcome: change
    velocity:
      at:
        near: sewing machine
      factor: down
      unchanged:
        near: pin cushion
- id: obj-sew-vel-04
  trajectory: scenes/sewing-table.yaml
  utterance: You can zip past the tape measure, no need to dawdle.
  expect:
    outcome: change
    velocity:
      at:
        near: tape measure
      factor: up
      unchanged:
        near: sewing machine
- id: obj-sew-vel-05
  trajectory: scenes/sewing-table.yaml
  utterance: Knock the speed down by about a third, would you.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.72
- id: obj-sew-frc-01
  trajectory: scenes/sewing-table.yaml
  utterance: Press a bit firmer, there's lint ground into the wood.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-sew-frc-02
  trajectory: scenes/sewing-table.yaml
  utterance: Mind the pins, lighter touch by the pincushion.
  expect:
    outcome: change
    force:
      at:
        near: pin cushion
      factor: down
      unchanged:
        near: sewing machine
- id: obj-sew-frc-03
  trajectory: scenes/sewing-table.yaml
  utterance: Really bear down on it, it's filthy.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.8
      - 3.0
- id: obj-sew-frc-04
  trajectory: scenes/sewing-table.yaml
  utterance: Not so heavy handed next to those scissors.
  expect:
    outcome: change
    force:
      at:
        near: fabric scissors
      factor: down
      unchanged:
        near: tape measure
- id: obj-sew-pos-01
  trajectory: scenes/sewing-table.yaml
  utterance: Get in closer to the machine, there's dust all round its foot.
  expect:
    outcome: change
    position:
      at:
        near: sewing machine
      toward: sewing machine
- id: obj-sew-pos-02
  trajectory: scenes/sewing-table.yaml
  utterance: Give the cotton reels a wide berth, I don't want them knocked over.
  expect:
    outcome: change
    position:
      at:
        near: thread spools
      away_from: thread spools
- id: obj-sew-pos-03
  trajectory: scenes/sewing-table.yaml
  utterance: Keep clear of the scissors please.
  expect:
    outcome: change
    position:
      at:
        near: fabric scissors
      away_from: fabric scissors
- id: obj-sew-pos-04
  trajectory: scenes/sewing-table.yaml
  utterance: Shift over to your left a little.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-sew-pos-05
  trajectory: scenes/sewing-table.yaml
  utterance: Could you work a bit further forward, towards the back edge?
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-sew-pos-06
  trajectory: scenes/sewing-table.yaml
  utterance: Bit lower, you're barely touching the top.
  expect:
    outcome: change
    position:
      at: all
      direction: down
- id: obj-sew-stage-01
  trajectory: scenes/sewing-table.yaml
  utterance: When you're coming in to start, go slower.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: &id001
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
      - 13
      - 14
      - 15
      - 16
      - 17
      - 18
      - 19
      - 20
      - 21
      - 22
      - 23
- id: obj-sew-stage-02
  trajectory: scenes/sewing-table.yaml
  utterance: Once you've finished, you can whizz back out.
  expect:
    outcome: change
    velocity:
      at:
      - 24
      - 25
      factor: up
      unchanged: *id001
- id: obj-sew-multi-01
  trajectory: scenes/sewing-table.yaml
  utterance: Slower and a bit gentler overall, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-sew-multi-02
  trajectory: scenes/sewing-table.yaml
  utterance: Faster generally but go softly by the pin cushion.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: pin cushion
      factor: down
      unchanged:
        near: sewing machine
- id: obj-sew-multi-03
  trajectory: scenes/sewing-table.yaml
  utterance: Stay away from the measuring tape and slow down while you're at it.
  expect:
    outcome: change
    position:
      at:
        near: tape measure
      away_from: tape measure
    velocity:
      at: all
      factor: down
- id: obj-sew-hist-01
  trajectory: scenes/sewing-table.yaml
  history:
  - utterance: Faster please.
    reply: "global:\n    velocity: 2.0\n\nI'm going faster."
  utterance: Just a touch more than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.8
- id: obj-sew-hist-02
  trajectory: scenes/sewing-table.yaml
  history:
  - utterance: Scrub harder.
    reply: "global:\n    force: 2.0\n\nI'll press harder."
  utterance: Hmm, put that back how it was.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-sew-hist-03
  trajectory: scenes/sewing-table.yaml
  history:
  - utterance: Keep away from the scissors.
    reply: "fabric scissors:\n    attract: 1/2.0\n\nI'll keep away from the fabric scissors."
  utterance: Sorry, I meant the sewing machine, not the scissors.
  expect:
    outcome: change
    position:
      at:
        near: sewing machine
      away_from: sewing machine
- id: obj-sew-hist-04
  trajectory: scenes/sewing-table.yaml
  history:
  - utterance: Something's off by the cotton reels.
    reply: "global:\n    clarification: true\n\nWhat would you like me to change near the thread spools?"
  utterance: Go slower there.
  expect:
    outcome: change
    velocity:
      at:
        near: thread spools
      factor: down
      unchanged:
        near: pin cushion
- id: obj-sew-asr-01
  trajectory: scenes/sewing-table.yaml
  utterance: go fast or past the tape measure
  expect:
    outcome: change
    velocity:
      at:
        near: tape measure
      factor: up
      unchanged:
        near: sewing machine
- id: obj-sew-asr-02
  trajectory: scenes/sewing-table.yaml
  utterance: be more jen tell near the sowing machine
  expect:
    outcome: change
    force:
      at:
        near: sewing machine
      factor: down
      unchanged:
        near: pin cushion
- id: obj-sew-asr-03
  trajectory: scenes/sewing-table.yaml
  utterance: slow her please
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-sew-stop-01
  trajectory: scenes/sewing-table.yaml
  utterance: Stop, stop, the bobbin's fallen out!
  expect:
    outcome: stop
- id: obj-sew-stop-02
  trajectory: scenes/sewing-table.yaml
  utterance: Stop pushing so hard on the wood.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-sew-stop-03
  trajectory: scenes/sewing-table.yaml
  utterance: Can you stop going so close to the pins?
  expect:
    outcome: change
    position:
      at:
        near: pin cushion
      away_from: pin cushion
- id: obj-sew-clar-01
  trajectory: scenes/sewing-table.yaml
  utterance: Hmm, I'm not keen on that, you know.
  expect:
    outcome: clarify
- id: obj-sew-clar-02
  trajectory: scenes/sewing-table.yaml
  utterance: That's not quite right round the machine.
  expect:
    outcome: clarify
- id: obj-sew-ign-01
  trajectory: scenes/sewing-table.yaml
  utterance: I made my granddaughter's christening gown on that machine.
  expect:
    outcome: ignore
- id: obj-sew-ign-02
  trajectory: scenes/sewing-table.yaml
  utterance: Where did I put my reading glasses, I wonder.
  expect:
    outcome: ignore
- id: obj-sew-imp-01
  trajectory: scenes/sewing-table.yaml
  utterance: Could you thread the needle for me while you're there?
  expect:
    outcome: no_change
- id: obj-sew-imp-02
  trajectory: scenes/sewing-table.yaml
  utterance: Go slower near the ironing pile.
  expect:
    outcome: no_change
