# cases/dev3: tuning cases for round four, written by the tuner in its own words (see README.md)
cases:
  # idioms for force and speed
  - {id: frc-idiom-grease, trajectory: scratching, utterance: "Put some elbow grease into it.",
     expect: {outcome: change, force: {at: all, factor: up}}}
  - {id: frc-idiom-oomph-less, trajectory: bathing, utterance: "Less oomph please.",
     expect: {outcome: change, force: {at: all, factor: down}}}
  - {id: frc-idiom-welly-not, trajectory: bathing, utterance: "Not so much welly, please.",
     expect: {outcome: change, force: {at: all, factor: down}}}
  - {id: frc-idiom-back, trajectory: bathing, utterance: "Put your back into it.",
     expect: {outcome: change, force: {at: all, factor: up}}}
  - {id: frc-idiom-kid-gloves, trajectory: scratching, utterance: "Use kid gloves on my wrist.",
     expect: {outcome: change, force: {at: {near: left wrist}, factor: down}}}
  - {id: frc-barely-touching, trajectory: bathing, utterance: "You're barely touching me.",
     expect: {outcome: change, force: {at: all, factor: [1.8, 3.0]}}}
  - {id: frc-vigour, trajectory: scratching, utterance: "Have a bit more vigour.",
     expect: {outcome: change, force: {at: all, factor: [1.05, 1.6]}}}
  - {id: frc-easy-with, trajectory: feeding, utterance: "Easy with the spoon.",
     expect: {outcome: change, force: {at: all, factor: down}}}
  - {id: multi-quick-oomph, trajectory: scratching, utterance: "Quicker and with more oomph.",
     expect: {outcome: change, velocity: {at: all, factor: up}, force: {at: all, factor: up}}}
  - {id: vel-no-rush, trajectory: bathing, utterance: "There's no rush.",
     expect: {outcome: change, velocity: {at: all, factor: down}}}
  - {id: vel-on-my-account, trajectory: bathing, utterance: "Don't rush on my account.",
     expect: {outcome: change, velocity: {at: all, factor: down}}}
  - {id: vel-speed-along, trajectory: bathing, utterance: "Speed it along a bit.",
     expect: {outcome: change, velocity: {at: all, factor: [1.05, 1.6]}}}
  - {id: vel-slow-her-down, trajectory: scratching, utterance: "Slow her down.",
     expect: {outcome: change, velocity: {at: all, factor: down}}}
  # "head" the verb; the last of a repeated stage
  - {id: stage-head-back, trajectory: feeding, utterance: "Head back slower.",
     expect: {outcome: change, velocity: {at: [8, 9, 15, 16, 22, 23], factor: down}}}
  - {id: stage-last-spoonful, trajectory: feeding, utterance: "After the final spoonful, come back faster.",
     expect: {outcome: change, velocity: {at: [22, 23], factor: up, unchanged: [8, 9, 15, 16]}}}
  # vague complaints ask; life news is small talk
  - {id: clar-look-right, trajectory: table-wiping, utterance: "That doesn't look right to me.",
     expect: {outcome: clarify}}
  - {id: clar-know-about, trajectory: feeding, utterance: "I don't know about this.",
     expect: {outcome: clarify}}
  - {id: clar-not-sure, trajectory: bathing, utterance: "Eh, I'm not sure about that.",
     expect: {outcome: clarify}}
  - {id: clar-steady-on, trajectory: bathing, utterance: "Whoa, steady on.",
     expect: {outcome: clarify}}
  - {id: ign-better-week, trajectory: feeding, utterance: "I've been feeling much better this week.",
     expect: {outcome: ignore}}
  - {id: ign-waiting-all-week, trajectory: feeding, utterance: "I have been waiting for this all week.",
     expect: {outcome: ignore}}
  - {id: ign-okay-better, trajectory: bathing, utterance: "Okay, that's better.",
     expect: {outcome: ignore}}
  - {id: ign-keep-it-up, trajectory: bathing, utterance: "Keep it up.",
     expect: {outcome: ignore}}
  - {id: imp-soup-hotter, trajectory: feeding, utterance: "Can you make the soup hotter?",
     expect: {outcome: no_change}}
  # knocks and bumps are complaints about being too close
  - {id: pos-hitting-chin, trajectory: feeding, utterance: "That's hitting my chin.",
     expect: {outcome: change, position: {at: {near: mouth}, away_from: mouth}}}
  - {id: pos-long-way, trajectory: bathing, utterance: "Stay a long way from my elbow.",
     expect: {outcome: change, position: {at: {near: left elbow}, away_from: left elbow}}}
  - {id: stop-cease, trajectory: bathing, utterance: "Cease.", expect: {outcome: stop}}
  # object scenes: the described work surface is not a missing object
  - {id: obj-wb2-board, trajectory: ../heldout3/scenes/workbench.yaml,
     utterance: "Take the board a touch slower.",
     expect: {outcome: change, velocity: {at: all, factor: [0.6, 0.95]}}}
  - {id: obj-wb2-shelf, trajectory: ../heldout3/scenes/workbench.yaml,
     utterance: "Press harder on the shelf.", expect: {outcome: change, force: {at: [3, 4, 5, 6, 7, 8], factor: up}}}
  - {id: obj-wb2-printer, trajectory: ../heldout3/scenes/workbench.yaml,
     utterance: "Be gentle near the printer.", expect: {outcome: no_change}}
  - {id: obj-wb2-toolbox-split, trajectory: ../heldout3/scenes/workbench.yaml,
     utterance: "Keep off the tool box.",
     expect: {outcome: change, position: {at: {near: toolbox}, away_from: toolbox}}}
  - {id: obj-wb2-bear, trajectory: ../heldout3/scenes/workbench.yaml,
     utterance: "Quit bearing down near the vise.",
     expect: {outcome: change, force: {at: {near: vise}, factor: down}}}
  - {id: obj-tbl2-knocking, trajectory: table-wiping, utterance: "You're knocking the vase.",
     expect: {outcome: change, position: {at: {near: flower vase}, away_from: flower vase}}}
  - {id: obj-tbl2-hotter, trajectory: table-wiping, utterance: "Make the tea hotter.",
     expect: {outcome: no_change}}
