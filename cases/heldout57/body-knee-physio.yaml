# cases/heldout57: held-back set, never tune on it (see README.md)
cases:
  - id: vel-knee-01
    trajectory: scenes/knee-physio.yaml
    utterance: "Could you take it a wee bit slower? I'm still a bit tender."
    expect: {outcome: change, velocity: {at: all, factor: [0.6, 0.95]}}
  - id: vel-knee-02
    trajectory: scenes/knee-physio.yaml
    utterance: "Honestly, you can get a move on, I've got the bus at half eleven."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: vel-knee-03
    trajectory: scenes/knee-physio.yaml
    utterance: "That's far too quick over the kneecap."
    expect: {outcome: change, velocity: {at: {near: right knee}, factor: [0.33, 0.56], unchanged: {near: right shin}}}
  - id: vel-knee-04
    trajectory: scenes/knee-physio.yaml
    utterance: "Reduce the stroke speed by half, please."
    expect: {outcome: change, velocity: {at: all, factor: [0.45, 0.55]}}
  - id: vel-knee-05
    trajectory: scenes/knee-physio.yaml
    utterance: "Mm, you could speed up a touch on the thigh bit, it's not sore there."
    expect: {outcome: change, velocity: {at: {near: right thigh}, factor: [1.05, 1.6], unchanged: {near: right knee}}}
  - id: frc-knee-01
    trajectory: scenes/knee-physio.yaml
    utterance: "Ow, easy, that's pressing right on the stitches."
    expect: {outcome: change, force: {at: {near: right knee}, factor: down}}
  - id: frc-knee-02
    trajectory: scenes/knee-physio.yaml
    utterance: "You can dig in a bit more on the thigh, it's really knotted up."
    expect: {outcome: change, force: {at: {near: right thigh}, factor: [1.05, 1.8], unchanged: {near: right knee}}}
  - id: frc-knee-03
    trajectory: scenes/knee-physio.yaml
    utterance: "Firmer all the way along, please, I can barely feel it."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: frc-knee-04
    trajectory: scenes/knee-physio.yaml
    utterance: "He's wincing every time you go over his knee, can you lighten up there?"
    expect: {outcome: change, force: {at: {near: right knee}, factor: down, unchanged: {near: right shin}}}
  - id: frc-knee-05
    trajectory: scenes/knee-physio.yaml
    utterance: "Drop the force by about thirty percent."
    expect: {outcome: change, force: {at: all, factor: [0.65, 0.78]}}
  - id: pos-knee-01
    trajectory: scenes/knee-physio.yaml
    utterance: "You're starting a bit low on the shin, could you come up nearer the knee?"
    expect: {outcome: change, position: {at: {near: right shin}, toward: right knee}}
  - id: pos-knee-02
    trajectory: scenes/knee-physio.yaml
    utterance: "Keep off the kneecap if you can, that's where they operated."
    expect: {outcome: change, position: {at: {near: right knee}, away_from: right knee}}
  - id: pos-knee-03
    trajectory: scenes/knee-physio.yaml
    utterance: "Further up my thigh, towards the hip, that's where it's tight."
    expect: {outcome: change, position: {at: {near: right thigh}, toward: right hip}}
  - id: pos-knee-04
    trajectory: scenes/knee-physio.yaml
    utterance: "Go a bit lower down the leg on the first part, nearer my ankle."
    expect: {outcome: change, position: {at: {near: right shin}, toward: right ankle}}
  - id: pos-knee-05
    trajectory: scenes/knee-physio.yaml
    utterance: "Could you get in closer round the knee? Feels like you're just skimming past it."
    expect: {outcome: change, position: {at: {near: right knee}, toward: right knee}}
  - id: pos-knee-06
    trajectory: scenes/knee-physio.yaml
    utterance: "Not so close to the shin bone, it's all bruised from the drip."
    expect: {outcome: change, position: {at: {near: right shin}, away_from: right shin}}
  - id: stage-knee-01
    trajectory: scenes/knee-physio.yaml
    utterance: "Slower when you're lowering onto my leg, you made me jump."
    expect: {outcome: change, velocity: {at: [2], factor: down, unchanged: {near: right knee}}}
  - id: stage-knee-02
    trajectory: scenes/knee-physio.yaml
    utterance: "Once you've finished you can whizz off a bit quicker, no need to hang about."
    expect: {outcome: change, velocity: {at: [17, 18], factor: up, unchanged: {near: right thigh}}}
  - id: stage-knee-03
    trajectory: scenes/knee-physio.yaml
    utterance: "Bring the arm in more gently at the start, it's a bit sudden."
    expect: {outcome: change, velocity: {at: [1, 2], factor: down, unchanged: {near: right knee}}}
  - id: multi-knee-01
    trajectory: scenes/knee-physio.yaml
    utterance: "Slower, and ease off the pressure over the knee."
    expect: {outcome: change, velocity: {at: all, factor: down}, force: {at: {near: right knee}, factor: down, unchanged: {near: right shin}}}
  - id: multi-knee-02
    trajectory: scenes/knee-physio.yaml
    utterance: "Bit firmer and a bit quicker, it's tickling more than anything."
    expect: {outcome: change, velocity: {at: all, factor: &id001 [1.05, 1.6]}, force: {at: all, factor: *id001}}
  - id: multi-knee-03
    trajectory: scenes/knee-physio.yaml
    utterance: "Press harder on the thigh but keep right away from the kneecap."
    expect: {outcome: change, force: {at: {near: right thigh}, factor: up, unchanged: {near: right shin}}, position: {at: {near: right knee}, away_from: right knee}}
  - id: multi-knee-04
    trajectory: scenes/knee-physio.yaml
    utterance: "Gentler and slower everywhere, I'm not long out of theatre."
    expect: {outcome: change, velocity: {at: all, factor: down}, force: {at: all, factor: down}}
  - id: hist-knee-01
    trajectory: scenes/knee-physio.yaml
    history:
      - utterance: "Press a bit harder on my thigh."
        reply: "right thigh:\n    force: 1.5\nI'm pressing a little harder on your thigh."
    utterance: "Give it a touch more welly, go on."
    expect: {outcome: change, force: {at: {near: right thigh}, factor: up, unchanged: {near: right knee}}}
  - id: hist-knee-02
    trajectory: scenes/knee-physio.yaml
    history:
      - utterance: "Speed up, love."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Whoa, no, that's far too fast now, put it back to what it was."
    expect: {outcome: change, velocity: {at: all, factor: [0.45, 0.56]}}
  - id: hist-knee-03
    trajectory: scenes/knee-physio.yaml
    history:
      - utterance: "Softer there."
        reply: "right shin:\n    force: 1/2.0\nI'll be gentler on your shin."
    utterance: "No, not the shin, I meant the knee."
    expect: {outcome: change, force: {at: {near: right knee}, factor: down}}
  - id: hist-knee-04
    trajectory: scenes/knee-physio.yaml
    history:
      - utterance: "That feels a bit funny round the knee."
        reply: "global:\n    clarification: true\nWhat would you like me to change around your knee?"
    utterance: "It's just going over it too fast."
    expect: {outcome: change, velocity: {at: {near: right knee}, factor: down, unchanged: {near: right shin}}}
  - id: hist-knee-05
    trajectory: scenes/knee-physio.yaml
    history:
      - utterance: "Keep further off my kneecap."
        reply: "right knee:\n    attract: 1/2.0\nI'm keeping further away from your kneecap."
    utterance: "Actually go back the other way, it's fine to go over it."
    expect: {outcome: change, position: {at: {near: right knee}, toward: right knee}}
  - id: asr-knee-01
    trajectory: scenes/knee-physio.yaml
    utterance: "bit less pressure on the chin please"
    expect: {outcome: change, force: {at: {near: right shin}, factor: [0.6, 0.95], unchanged: {near: right knee}}}
  - id: asr-knee-02
    trajectory: scenes/knee-physio.yaml
    utterance: "slow dan over the knee cap its saw"
    expect: {outcome: change, velocity: {at: {near: right knee}, factor: down, unchanged: {near: right thigh}}}
  - id: asr-knee-03
    trajectory: scenes/knee-physio.yaml
    utterance: "can you press hard or on the thy"
    expect: {outcome: change, force: {at: {near: right thigh}, factor: up, unchanged: {near: right knee}}}
  - id: asr-knee-04
    trajectory: scenes/knee-physio.yaml
    utterance: "go fast her all the way along"
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: stop-knee-01
    trajectory: scenes/knee-physio.yaml
    utterance: "Stop! Stop, it's catching my stitches."
    expect: {outcome: stop}
  - id: stop-knee-02
    trajectory: scenes/knee-physio.yaml
    utterance: "Can you stop for a minute, I need to cough."
    expect: {outcome: stop}
  - id: stop-knee-03
    trajectory: scenes/knee-physio.yaml
    utterance: "Right, stop now please, I think that's plenty for today."
    expect: {outcome: stop}
  - id: stop-knee-04
    trajectory: scenes/knee-physio.yaml
    utterance: "Could you stop digging in so much over my knee?"
    expect: {outcome: change, force: {at: {near: right knee}, factor: down, unchanged: {near: right shin}}}
  - id: clar-knee-01
    trajectory: scenes/knee-physio.yaml
    utterance: "Hmm, no, that's not how she does it at the clinic."
    expect: {outcome: clarify}
  - id: clar-knee-02
    trajectory: scenes/knee-physio.yaml
    utterance: "Something about that doesn't sit right with my knee."
    expect: {outcome: clarify}
  - id: clar-knee-03
    trajectory: scenes/knee-physio.yaml
    utterance: "Ooh. I'm not sure I like that, you know."
    expect: {outcome: clarify}
  - id: ign-knee-01
    trajectory: scenes/knee-physio.yaml
    utterance: "The physio reckons I'll be back on the golf course by spring."
    expect: {outcome: ignore}
  - id: ign-knee-02
    trajectory: scenes/knee-physio.yaml
    utterance: "Is that the same gel they give footballers?"
    expect: {outcome: no_change}
  - id: ign-knee-03
    trajectory: scenes/knee-physio.yaml
    utterance: "Sorry, that's just my phone going, ignore it."
    expect: {outcome: ignore}
  - id: imp-knee-01
    trajectory: scenes/knee-physio.yaml
    utterance: "Could you do my heel as well while you're down that end?"
    expect: {outcome: no_change}
  - id: imp-knee-02
    trajectory: scenes/knee-physio.yaml
    utterance: "Can you warm the gel up a bit first next time?"
    expect: {outcome: no_change}
