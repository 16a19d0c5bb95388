# cases/heldout21: held-back set, never tune on it (see README.md)
cases:
  - id: obj-rol-vel-01
    trajectory: scenes/rollator.yaml
    utterance: "You could speed up a wee bit, pet."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: obj-rol-vel-02
    trajectory: scenes/rollator.yaml
    utterance: "Whoa, that's far too quick for my liking."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: obj-rol-vel-03
    trajectory: scenes/rollator.yaml
    utterance: "Do the seat at half the speed, would you?"
    expect:
      outcome: change
      velocity: {at: {near: seat}, factor: down, unchanged: {near: left handle}}
  - id: obj-rol-frc-01
    trajectory: scenes/rollator.yaml
    utterance: "Give the seat a proper scrub, somebody spilt soup on it."
    expect:
      outcome: change
      force: {at: {near: seat}, factor: up, unchanged: {near: right handle}}
  - id: obj-rol-frc-02
    trajectory: scenes/rollator.yaml
    utterance: "Lighter on the handles, the foam's starting to come away."
    expect:
      outcome: change
      force: {at: [3, 4, 14, 15], factor: down, unchanged: [7, 8, 9, 10]}
  - id: obj-rol-frc-03
    trajectory: scenes/rollator.yaml
    utterance: "A tad firmer all over, if you don't mind."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: obj-rol-frc-04
    trajectory: scenes/rollator.yaml
    utterance: "Don't press so hard on the basket, it's only thin wire."
    expect:
      outcome: change
      force: {at: {near: basket}, factor: down, unchanged: {near: left handle}}
  - id: obj-rol-pos-att-01
    trajectory: scenes/rollator.yaml
    utterance: "Get in a bit closer to the walking stick holder, muck builds up round there."
    expect:
      outcome: change
      position: {at: {near: walking stick holder}, toward: walking stick holder}
  - id: obj-rol-pos-rep-01
    trajectory: scenes/rollator.yaml
    utterance: "Don't get too close to the basket, my purse is still in it."
    expect:
      outcome: change
      position: {at: {near: basket}, away_from: basket}
  - id: obj-rol-pos-rep-02
    trajectory: scenes/rollator.yaml
    utterance: "Keep clear of the right handle, that's where the brake cable runs."
    expect:
      outcome: change
      position: {at: {near: right handle}, away_from: right handle}
  - id: obj-rol-pos-att-02
    trajectory: scenes/rollator.yaml
    utterance: "Hug the left handle a bit tighter, you're missing half of it."
    expect:
      outcome: change
      position: {at: {near: left handle}, toward: left handle}
  - id: obj-rol-pos-dir-01
    trajectory: scenes/rollator.yaml
    utterance: "Come a bit further forward, you're only getting the back edge of the seat."
    expect:
      outcome: change
      position: {at: {near: seat}, direction: forward}
  - id: obj-rol-pos-dir-02
    trajectory: scenes/rollator.yaml
    utterance: "Lower down a touch, love."
    expect:
      outcome: change
      position: {at: all, direction: down}
  - id: obj-rol-pos-dir-03
    trajectory: scenes/rollator.yaml
    utterance: "Budge over to the left an inch or so."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: obj-rol-stage-01
    trajectory: scenes/rollator.yaml
    utterance: "Come in slower at the start, I don't want it rolling off."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]}
  - id: obj-rol-stage-02
    trajectory: scenes/rollator.yaml
    utterance: "You can speed up once you've finished and you're pulling away."
    expect:
      outcome: change
      velocity: {at: [16, 17], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]}
  - id: obj-rol-stage-03
    trajectory: scenes/rollator.yaml
    utterance: "Ease off the pace on your way out, you nearly clipped the door frame last time."
    expect:
      outcome: change
      velocity: {at: [16, 17], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]}
  - id: obj-rol-multi-01
    trajectory: scenes/rollator.yaml
    utterance: "Slower on the seat, and a bit harder on it too."
    expect:
      outcome: change
      velocity: {at: {near: seat}, factor: down, unchanged: {near: left handle}}
      force: {at: {near: seat}, factor: [1.03, 1.6], unchanged: {near: left handle}}
  - id: obj-rol-multi-02
    trajectory: scenes/rollator.yaml
    utterance: "Speed it up overall, but go easy on the pressure at the basket."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: basket}, factor: down, unchanged: {near: left handle}}
  - id: obj-rol-multi-03
    trajectory: scenes/rollator.yaml
    utterance: "Quicker, and keep further away from the walking stick holder."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      position: {at: {near: walking stick holder}, away_from: walking stick holder}
  - id: obj-rol-hist-01
    trajectory: scenes/rollator.yaml
    history:
      - utterance: "Go slower on the seat."
        reply: "seat:\n    velocity: 1/2.0\nI'll go slower on the seat."
    utterance: "Actually, same for the basket as well."
    expect:
      outcome: change
      velocity: {at: {near: basket}, factor: down, unchanged: {near: left handle}}
  - id: obj-rol-hist-02
    trajectory: scenes/rollator.yaml
    history:
      - utterance: "Press harder on the right handle."
        reply: "right handle:\n    force: 2.0\nI'll press harder on the right handle."
    utterance: "Undo that, please, it's squeaking now."
    expect:
      outcome: change
      force: {at: {near: right handle}, factor: down, unchanged: {near: left handle}}
  - id: obj-rol-hist-03
    trajectory: scenes/rollator.yaml
    history:
      - utterance: "Much faster."
        reply: "global:\n    velocity: 2.5\nI'm going much faster."
    utterance: "Hmm, that's a bit too fast now, knock it back a little."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: obj-rol-hist-04
    trajectory: scenes/rollator.yaml
    history:
      - utterance: "Oh, I'm not sure about that."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "The handles, you're being too rough on them."
    expect:
      outcome: change
      force: {at: [3, 4, 14, 15], factor: down, unchanged: [7, 8, 9, 10]}
  - id: obj-rol-asr-01
    trajectory: scenes/rollator.yaml
    utterance: "closer to the walking stick older"
    expect:
      outcome: change
      position: {at: {near: walking stick holder}, toward: walking stick holder}
  - id: obj-rol-asr-02
    trajectory: scenes/rollator.yaml
    utterance: "go slow a round the bask it"
    expect:
      outcome: change
      velocity: {at: {near: basket}, factor: down, unchanged: {near: right handle}}
  - id: obj-rol-asr-03
    trajectory: scenes/rollator.yaml
    utterance: "less pressure on the write handle"
    expect:
      outcome: change
      force: {at: {near: right handle}, factor: down, unchanged: {near: seat}}
  - id: obj-rol-asr-04
    trajectory: scenes/rollator.yaml
    utterance: "right you can go fast her then"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: obj-rol-stop-01
    trajectory: scenes/rollator.yaml
    utterance: "Stop, stop, my grandson's grabbed hold of it!"
    expect:
      outcome: stop
  - id: obj-rol-stop-not-01
    trajectory: scenes/rollator.yaml
    utterance: "Stop scrubbing the seat so hard, it's only fabric."
    expect:
      outcome: change
      force: {at: {near: seat}, factor: down, unchanged: {near: right handle}}
  - id: obj-rol-stop-not-02
    trajectory: scenes/rollator.yaml
    utterance: "Don't stop now, you're nearly done, just keep going."
    expect:
      outcome: ignore
  - id: obj-rol-clar-01
    trajectory: scenes/rollator.yaml
    utterance: "Ooh, I don't like the way it's doing that."
    expect:
      outcome: clarify
  - id: obj-rol-clar-02
    trajectory: scenes/rollator.yaml
    utterance: "Is it meant to be doing that with the basket?"
    expect:
      outcome: clarify
  - id: obj-rol-ign-01
    trajectory: scenes/rollator.yaml
    utterance: "I've had this walker since my hip operation."
    expect:
      outcome: ignore
  - id: obj-rol-imp-01
    trajectory: scenes/rollator.yaml
    utterance: "Do the wheels as well, they're filthy from the garden."
    expect:
      outcome: no_change
  - id: obj-rol-imp-02
    trajectory: scenes/rollator.yaml
    utterance: "Could you make the cloth a bit wetter?"
    expect:
      outcome: no_change
