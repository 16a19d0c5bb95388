# cases/heldout55: held-back set, never tune on it (see README.md)
cases:

- id: obj-tkm-vel-01
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Could you get a move on? There's a queue forming behind me.
  expect:
    outcome: change
    velocity: {at: all, factor: up}

- id: obj-tkm-vel-02
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Just a smidge slower, if you don't mind.
  expect:
    outcome: change
    velocity: {at: all, factor: [0.6, 0.95]}

- id: obj-tkm-vel-03
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Take it nice and slow over the card reader, it's a bit fiddly.
  expect:
    outcome: change
    velocity: {at: {near: card reader}, factor: down, unchanged: {near: banknote slot}}

- id: obj-tkm-vel-04
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Cut your speed by half, love.
  expect:
    outcome: change
    velocity: {at: all, factor: [0.45, 0.55]}

- id: obj-tkm-frc-01
  trajectory: scenes/station-ticket-machine.yaml
  utterance: You're hardly touching the thing, it needs some proper elbow grease.
  expect:
    outcome: change
    force: {at: all, factor: up}

- id: obj-tkm-frc-02
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Go easy on the touch screen, those scratch ever so easily.
  expect:
    outcome: change
    force: {at: {near: touch screen}, factor: down, unchanged: {near: ticket tray}}

- id: obj-tkm-frc-03
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Could you ease off the pressure just a touch, it's squeaking.
  expect:
    outcome: change
    force: {at: all, factor: [0.6, 0.95]}

- id: obj-tkm-pos-01
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Get right in around the card reader, there's grime all round the edge of it.
  expect:
    outcome: change
    position: {at: {near: card reader}, toward: card reader}

- id: obj-tkm-pos-02
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Keep clear of the coin slot, I don't want the cloth snagging in it.
  expect:
    outcome: change
    position: {at: {near: coin slot}, away_from: coin slot}

- id: obj-tkm-pos-03
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Bit more to the left, you're missing the edge of the panel.
  expect:
    outcome: change
    position: {at: all, direction: left}

- id: obj-tkm-pos-04
  trajectory: scenes/station-ticket-machine.yaml
  utterance: You're wiping too low, come up a few centimetres.
  expect:
    outcome: change
    position: {at: all, direction: up}

- id: obj-tkm-pos-05
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Not so close to the help button, you'll set the intercom off.
  expect:
    outcome: change
    position: {at: {near: help button}, away_from: help button}

- id: obj-tkm-pos-06
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Get in closer to the ticket tray, that's where all the sticky mess is.
  expect:
    outcome: change
    position: {at: {near: ticket tray}, toward: ticket tray}

- id: obj-tkm-stage-01
  trajectory: scenes/station-ticket-machine.yaml
  utterance: You can whizz back to the start once you've finished the panel.
  expect:
    outcome: change
    velocity: {at: [24, 25], factor: up, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]}

- id: obj-tkm-stage-02
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Come in slowly at the beginning, I don't want you bumping the machine.
  expect:
    outcome: change
    velocity: {at: [1, 2], factor: down, unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]}

- id: obj-tkm-multi-01
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Slower and a bit gentler, please, it's an old machine.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: [0.6, 0.95]}

- id: obj-tkm-multi-02
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Scrub the ticket tray harder, and speed up generally.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: {near: ticket tray}, factor: up, unchanged: {near: help button}}

- id: obj-tkm-multi-03
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Stay away from the banknote slot and go a wee bit quicker.
  expect:
    outcome: change
    velocity: {at: all, factor: [1.05, 1.6]}
    position: {at: {near: banknote slot}, away_from: banknote slot}

- id: obj-tkm-hist-01
  trajectory: scenes/station-ticket-machine.yaml
  history:
  - utterance: Go a bit faster.
    reply: "global:\n    velocity: 1.5\nI'm going a bit faster."
  utterance: Ooh, a tad more, go on.
  expect:
    outcome: change
    velocity: {at: all, factor: [1.05, 1.8]}

- id: obj-tkm-hist-02
  trajectory: scenes/station-ticket-machine.yaml
  history:
  - utterance: Gentler on the keypad.
    reply: "keypad:\n    force: 1/2.0\nI'll be gentler on the keypad."
  utterance: On second thoughts, put it back the way you had it.
  expect:
    outcome: change
    force: {at: {near: keypad}, factor: up, unchanged: {near: help button}}

- id: obj-tkm-hist-03
  trajectory: scenes/station-ticket-machine.yaml
  history:
  - utterance: Move over to the right a touch.
    reply: "global:\n    shift:\n        right: 0.02\nI'm moving a touch to the right."
  utterance: No no, the other way, I meant my left.
  expect:
    outcome: change
    position: {at: all, direction: left}

- id: obj-tkm-hist-04
  trajectory: scenes/station-ticket-machine.yaml
  history:
  - utterance: That's not right by the card reader.
    reply: "global:\n    clarification: true\nWhat would you like me to change at the card reader?"
  utterance: You're rubbing it far too hard.
  expect:
    outcome: change
    force: {at: {near: card reader}, factor: down}

- id: obj-tkm-asr-01
  trajectory: scenes/station-ticket-machine.yaml
  utterance: fast or please I've got a train to catch
  expect:
    outcome: change
    velocity: {at: all, factor: up}

- id: obj-tkm-asr-02
  trajectory: scenes/station-ticket-machine.yaml
  utterance: keep away from the corn slot
  expect:
    outcome: change
    position: {at: {near: coin slot}, away_from: coin slot}

- id: obj-tkm-asr-03
  trajectory: scenes/station-ticket-machine.yaml
  utterance: go jen tell round the car reader
  expect:
    outcome: change
    force: {at: {near: card reader}, factor: down, unchanged: {near: banknote slot}}

- id: obj-tkm-asr-04
  trajectory: scenes/station-ticket-machine.yaml
  utterance: slow down by the ticket train
  expect:
    outcome: change
    velocity: {at: {near: ticket tray}, factor: down, unchanged: {near: help button}}

- id: obj-tkm-stop-01
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Stop, stop, that gentleman wants to buy a ticket.
  expect:
    outcome: stop

- id: obj-tkm-stop-02
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Stop! You've caught the cloth on something.
  expect:
    outcome: stop

- id: obj-tkm-stop-03
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Stop leaning on the screen so heavily, you'll crack it.
  expect:
    outcome: change
    force: {at: {near: touch screen}, factor: down}

- id: obj-tkm-clar-01
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Hmm, I'm not keen on that, to be honest.
  expect:
    outcome: clarify

- id: obj-tkm-clar-02
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Something's off around the help button.
  expect:
    outcome: clarify

- id: obj-tkm-clar-03
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Oh dear, that doesn't look right at all.
  expect:
    outcome: clarify

- id: obj-tkm-ign-01
  trajectory: scenes/station-ticket-machine.yaml
  utterance: These machines never take my railcard, you know.
  expect:
    outcome: ignore

- id: obj-tkm-ign-02
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Is the twelve fifteen to Leeds still running, do you know?
  expect:
    outcome: no_change

- id: obj-tkm-imp-01
  trajectory: scenes/station-ticket-machine.yaml
  utterance: While you're at it, give the timetable poster a wipe.
  expect:
    outcome: no_change

- id: obj-tkm-imp-02
  trajectory: scenes/station-ticket-machine.yaml
  utterance: Mind the litter bin next to it.
  expect:
    outcome: no_change
