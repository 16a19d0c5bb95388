# cases/heldout30: held-back set, never tune on it (see README.md)
cases:
- id: obj-pet-vel-01
  trajectory: scenes/pet-corner-mat.yaml
  utterance: You're dawdling. Pick up the pace a bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-pet-vel-02
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Can you go at about half that speed?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.47
      - 0.53
- id: obj-pet-vel-03
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Go slower around the bowls so you don't slop water everywhere.
  expect:
    outcome: change
    velocity:
      at:
        near: water bowl
      factor: down
      unchanged:
        near: toy basket
- id: obj-pet-vel-04
  trajectory: scenes/pet-corner-mat.yaml
  utterance: It's taking ages, could you go loads faster?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: obj-pet-frc-01
  trajectory: scenes/pet-corner-mat.yaml
  utterance: There's dried-on food, so really scrub hard by the food bowl.
  expect:
    outcome: change
    force:
      at:
        near: food bowl
      factor: up
      unchanged:
        near: dog bed
- id: obj-pet-frc-02
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Not quite so much elbow grease, eh?
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-pet-frc-03
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Press about a third harder.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.28
      - 1.4
- id: obj-pet-pos-01
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Wipe right up close to the tin, that's where the crumbs collect.
  expect:
    outcome: change
    position:
      at:
        near: treat tin
      toward: treat tin
- id: obj-pet-pos-02
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Keep your distance from the dog bed, he's asleep in it.
  expect:
    outcome: change
    position:
      at:
        near: dog bed
      away_from: dog bed
- id: obj-pet-pos-03
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Move along to the left a little.
  expect:
    outcome: change
    position:
      at: &id001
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
      direction: left
- id: obj-pet-pos-04
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Shift it over to the right a few centimetres.
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: obj-pet-pos-05
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Could you wipe a bit closer to where I'm sitting?
  expect:
    outcome: change
    position:
      at: *id001
      direction: back
- id: obj-pet-pos-06
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Don't get so close to the food bowl, you keep nudging it.
  expect:
    outcome: change
    position:
      at:
        near: food bowl
      away_from: food bowl
- id: obj-pet-stage-01
  trajectory: scenes/pet-corner-mat.yaml
  utterance: On your way back up, you can speed up.
  expect:
    outcome: change
    velocity:
      at:
      - 16
      factor: up
      unchanged: &id002
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
      - 13
- id: obj-pet-stage-02
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Take it slow while you're coming down to the mat.
  expect:
    outcome: change
    velocity:
      at:
      - 2
      factor: down
      unchanged: *id002
- id: obj-pet-multi-01
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Faster and firmer, it's filthy.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: up
- id: obj-pet-multi-02
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Go easy on the pressure round the water bowl but you can go quicker overall.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: water bowl
      factor: down
      unchanged:
        near: toy basket
- id: obj-pet-multi-03
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Steer clear of the toy basket and ease up a bit on the pressing.
  expect:
    outcome: change
    position:
      at:
        near: toy basket
      away_from: toy basket
    force:
      at: all
      factor: down
- id: obj-pet-hist-01
  trajectory: scenes/pet-corner-mat.yaml
  history:
  - utterance: Be gentler near the food bowl.
    reply: "food bowl:\n    force: 1/2.0\nI'll be gentler around the food bowl."
  utterance: Sorry, I meant the water bowl, not the food one.
  expect:
    outcome: change
    force:
      at:
        near: water bowl
      factor: down
- id: obj-pet-hist-02
  trajectory: scenes/pet-corner-mat.yaml
  history:
  - utterance: Speed up a bit.
    reply: "global:\n    velocity: 1.5\nI'm speeding up a little."
  utterance: Ooh, too much, knock it back down again.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-pet-hist-03
  trajectory: scenes/pet-corner-mat.yaml
  history:
  - utterance: Hmm, I'm not sure about that.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're leaning on it far too heavily.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-pet-hist-04
  trajectory: scenes/pet-corner-mat.yaml
  history:
  - utterance: Move closer to the treat tin.
    reply: "treat tin:\n    attract: 2.0\nI'm moving closer to the treat tin."
  utterance: Even closer than that.
  expect:
    outcome: change
    position:
      at:
        near: treat tin
      toward: treat tin
- id: obj-pet-asr-01
  trajectory: scenes/pet-corner-mat.yaml
  utterance: slow down by the water bowel
  expect:
    outcome: change
    velocity:
      at:
        near: water bowl
      factor: down
      unchanged:
        near: treat tin
- id: obj-pet-asr-02
  trajectory: scenes/pet-corner-mat.yaml
  utterance: press harder round the food bull
  expect:
    outcome: change
    force:
      at:
        near: food bowl
      factor: up
      unchanged:
        near: dog bed
- id: obj-pet-asr-03
  trajectory: scenes/pet-corner-mat.yaml
  utterance: keep away from the dog bet
  expect:
    outcome: change
    position:
      at:
        near: dog bed
      away_from: dog bed
- id: obj-pet-asr-04
  trajectory: scenes/pet-corner-mat.yaml
  utterance: gentle or near the treat in
  expect:
    outcome: change
    force:
      at:
        near: treat tin
      factor: down
      unchanged:
        near: water bowl
- id: obj-pet-stop-01
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Stop, the dog's coming!
  expect:
    outcome: stop
- id: obj-pet-stop-02
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Right, that's enough for today. Stop, please.
  expect:
    outcome: stop
- id: obj-pet-stop-03
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Stop getting so close to the water bowl, you'll tip it.
  expect:
    outcome: change
    position:
      at:
        near: water bowl
      away_from: water bowl
- id: obj-pet-clar-01
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Hang on, that's not right.
  expect:
    outcome: clarify
- id: obj-pet-clar-02
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Something about the treat tin bit isn't working for me.
  expect:
    outcome: clarify
- id: obj-pet-clar-03
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Eh, I dunno, it looks a bit odd.
  expect:
    outcome: clarify
- id: obj-pet-ign-01
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Biscuit's been a good boy today, haven't you, Biscuit?
  expect:
    outcome: ignore
- id: obj-pet-ign-02
  trajectory: scenes/pet-corner-mat.yaml
  utterance: I must remember to buy more dog food on Thursday.
  expect:
    outcome: ignore
- id: obj-pet-imp-01
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Mind the litter tray in the corner.
  expect:
    outcome: no_change
- id: obj-pet-imp-02
  trajectory: scenes/pet-corner-mat.yaml
  utterance: Slow down by the bird cage, the budgie gets frightened.
  expect:
    outcome: no_change
