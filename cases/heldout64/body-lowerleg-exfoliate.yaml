# cases/heldout64: held-back set, never tune on it (see README.md)
cases:
  - id: vel-llx-01
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "You're rushing it a bit, there's no prize for finishing first."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: vel-llx-02
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Can we crack on? This is taking forever."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: vel-llx-03
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Go slower over the ankle bone."
    expect: {outcome: change, velocity: {at: {near: left ankle}, factor: down, unchanged: {near: left knee}}}
  - id: vel-llx-04
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "A tiny bit quicker would be nice."
    expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}
  - id: vel-llx-05
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Can you do it three times as fast?"
    expect: {outcome: change, velocity: {at: all, factor: [1.9, 3.05]}}
  - id: frc-llx-01
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Scrub harder, it's not shifting any of the dry skin."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: frc-llx-02
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Ow, that's rough on my ankle."
    expect: {outcome: change, force: {at: {near: left ankle}, factor: down, unchanged: {near: left knee}}}
  - id: frc-llx-03
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "A little firmer on the shin, please."
    expect: {outcome: change, force: {at: {near: left shin}, factor: [1.05, 1.8]}}
  - id: frc-llx-04
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Much lighter, my skin's like paper these days."
    expect: {outcome: change, force: {at: all, factor: [0.33, 0.56]}}
  - id: frc-llx-05
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Could you double the pressure?"
    expect: {outcome: change, force: {at: all, factor: [1.9, 2.1]}}
  - id: pos-llx-01
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Keep off my foot, I'm ticklish."
    expect: {outcome: change, position: {at: {closest: left foot, count: 3}, away_from: left foot}}
  - id: pos-llx-02
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Work further up my leg, would you."
    expect: {outcome: change, position: {at: {near: left ankle}, toward: left shin}}
  - id: pos-llx-03
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "You're nearly on my kneecap, keep lower than that."
    expect: {outcome: change, position: {at: {near: left knee}, away_from: left knee}}
  - id: pos-llx-04
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Bring it lower down my leg, nearer the ankle."
    expect: {outcome: change, position: {at: {near: left shin}, toward: left ankle}}
  - id: pos-llx-05
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Get right up under the knee, that's where it's flakiest."
    expect: {outcome: change, position: {at: {near: left shin}, toward: left knee}}
  - id: pos-llx-06
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Not so close to that ankle bone, it's tender."
    expect: {outcome: change, position: {at: {near: left ankle}, away_from: left ankle}}
  - id: stage-llx-01
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Come in a bit slower at the beginning, I don't like it swooping at me."
    expect: {outcome: change, velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]}}
  - id: stage-llx-02
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "No need to dawdle on your way back out, you can nip off quicker."
    expect: {outcome: change, velocity: {at: [17, 18], factor: up, unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]}}
  - id: stage-llx-03
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "When you're heading off at the end, slow it right down."
    expect: {outcome: change, velocity: {at: [17, 18], factor: down, unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]}}
  - id: multi-llx-01
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Bit slower and a bit gentler with the mitt, please."
    expect: {outcome: change, velocity: {at: all, factor: down}, force: {at: all, factor: [0.5, 0.97]}}
  - id: multi-llx-02
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Speed up on the shin but go easy over my ankle."
    expect: {outcome: change, velocity: {at: {near: left shin}, factor: up}, force: {at: {near: left ankle}, factor: down, unchanged: {near: left knee}}}
  - id: multi-llx-03
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Keep away from my kneecap and slow down a touch."
    expect: {outcome: change, position: {at: {near: left knee}, away_from: left knee}, velocity: {at: {near: left knee}, factor: [0.5, 0.97]}}
  - id: hist-llx-01
    trajectory: scenes/lowerleg-exfoliate.yaml
    history:
      - utterance: "Scrub a bit harder."
        reply: "global:\n    force: 1.4\nI'm scrubbing a bit harder."
    utterance: "Little bit more again."
    expect: {outcome: change, force: {at: all, factor: [1.05, 1.8]}}
  - id: hist-llx-02
    trajectory: scenes/lowerleg-exfoliate.yaml
    history:
      - utterance: "Slow down around my ankle."
        reply: "left ankle:\n    velocity: 1/2.0\nI'm slowing down around your ankle."
    utterance: "Put that back how it was, actually."
    expect: {outcome: change, velocity: {at: {near: left ankle}, factor: up}}
  - id: hist-llx-03
    trajectory: scenes/lowerleg-exfoliate.yaml
    history:
      - utterance: "That's not right."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Too rough, that's what."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: hist-llx-04
    trajectory: scenes/lowerleg-exfoliate.yaml
    history:
      - utterance: "Go further up my leg."
        reply: "left shin:\n    attract: 2.0\nI'm moving further up your leg."
    utterance: "Too far now, back down a little."
    expect: {outcome: change, position: {at: {near: left ankle}, toward: left ankle}}
  - id: hist-llx-05
    trajectory: scenes/lowerleg-exfoliate.yaml
    history:
      - utterance: "Go a bit quicker."
        reply: "global:\n    velocity: 1.3\nI'm going a bit quicker."
    utterance: "No, the opposite, I meant slower."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: asr-llx-01
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "could you be gentle are on my uncle"
    expect: {outcome: change, force: {at: {near: left ankle}, factor: down}}
  - id: asr-llx-02
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "scrap hard or it's not doing much"
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: asr-llx-03
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "stay off my nee cap"
    expect: {outcome: change, position: {at: {near: left knee}, away_from: left knee}}
  - id: asr-llx-04
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "could use low down on my shin a bit"
    expect: {outcome: change, velocity: {at: {near: left shin}, factor: down}}
  - id: asr-llx-05
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "go fast her on the way back"
    expect: {outcome: change, velocity: {at: [17, 18], factor: up, unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]}}
  - id: stop-llx-01
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Stop! That's my bad leg."
    expect: {outcome: stop}
  - id: stop-llx-02
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Sorry, please stop, I'm desperate for the toilet."
    expect: {outcome: stop}
  - id: stop-llx-03
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "That'll do for today, you can stop the scrubbing now."
    expect: {outcome: stop}
  - id: stop-llx-04
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "No need to stop, just ease off the pressure a little."
    expect: {outcome: change, force: {at: all, factor: [0.5, 0.97]}}
  - id: clar-llx-01
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Hmm, that feels funny on my shin."
    expect: {outcome: clarify}
  - id: clar-llx-02
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "I'm not sure I like that."
    expect: {outcome: clarify}
  - id: clar-llx-03
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Funny, my carer never does it that way."
    expect: {outcome: clarify}
  - id: ign-llx-01
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "My daughter got me this scrub for Christmas."
    expect: {outcome: ignore}
  - id: ign-llx-02
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Do you know if it's meant to rain this afternoon?"
    expect: {outcome: no_change}
  - id: ign-llx-03
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Ooh, that mitt's cold."
    expect: {outcome: no_change}
  - id: imp-llx-01
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Could you do my back as well while you're there?"
    expect: {outcome: no_change}
  - id: imp-llx-02
    trajectory: scenes/lowerleg-exfoliate.yaml
    utterance: "Can you make the scrub a bit less gritty?"
    expect: {outcome: no_change}
