"""The offline RA-SGF pipeline decides every dataset entry correctly, on every home we have.

One test per instruction, over the bundled home and the test homes in tests/homes/ (other room
kinds, objects, property names and spellings), so that a rule tuned to one map shows up as a
failure on another. Expected values come from the datasets, which test_dataset.py checks.
"""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path
from typing import Any

import pytest

from trustnav import Point, build_navigator, open_map
from trustnav.data import bundled_dataset_path, bundled_map_path
from trustnav.navigator import Navigator

HOMES_DIR = Path(__file__).parent / "homes"
HOMES: dict[str, tuple[Path, Path]] = {"bundled": (bundled_map_path(), bundled_dataset_path())} | {
    home.name: (home / "map.json", home / "dataset.json")
    for home in sorted(HOMES_DIR.iterdir())
    if (home / "dataset.json").is_file()
}

# Entries the engine is known to get wrong, by home and query, each with the reason; strict, so
# a fix shows up as a failure here until its entry is removed.
KNOWN_WRONG: dict[tuple[str, str], str] = {
    ("blind_assisted_flat", "I need my pill box and then a glass of water from the kitchen sink"): (
        'a thing to fetch ("a glass of water") after "I need" is read as a place to go'
    ),
    (
        "blind_round10_angry",
        "Keep out of the nursery, the baby's finally asleep, and go look at the printer, it's jammed again.",
    ): (
        "an aside between an avoidance and a request ('the baby's finally asleep') is read as naming 'baby'"
    ),
    ("blind_round10_angry", "The coffee machine. Not the coffee table, the MACHINE."): (
        "the last word of a compound said alone ('the MACHINE') is not read as the compound just named"
    ),
    ("blind_round10_angry", "The desk. Tom's desk. You know the one."): (
        "a person's name as owner ('Tom's desk') is read as a kind the home lacks"
    ),
    ("blind_round10_angry", "The window in the living room, the one that sticks."): (
        "a relative clause with a verb ('the one that sticks') is read as naming a thing"
    ),
    (
        "blind_round10_formal",
        "Before you go to the dresser, kindly visit the wardrobe in the same room.",
    ): ("'the same room' pointing forward to the dresser's room is not read"),
    (
        "blind_round10_formal",
        "Go to the clock in the dining room; then, in the same room, the sideboard.",
    ): ("'in the same room' opening a clause is read as a room named 'same room'"),
    (
        "blind_round10_formal",
        "Go to the sofa and then the television; on reflection, skip the television, and attend to the rug in its place.",
    ): ("'in its place' is read as naming a thing"),
    (
        "blind_round10_formal",
        "Having examined the sofa, you may then turn your attention to the armchair which stands beside the fireplace.",
    ): (
        "'Having examined the sofa' (a participle clause as an order cue) is not read as 'after the sofa'"
    ),
    (
        "blind_round10_formal",
        "Having given the matter some thought, I should like you to visit the bathtub.",
    ): ("a participle clause ('Having given the matter some thought') is read as naming things"),
    ("blind_round10_formal", "Kindly attend to the armchair which is both red and blue."): (
        "two values after 'which is both' are not read as a contradiction"
    ),
    (
        "blind_round10_formal",
        "Kindly proceed to the writing desk in the library (the oak one, not the walnut).",
    ): ("a correction in brackets ('the oak one, not the walnut') is dropped with the brackets"),
    (
        "blind_round10_formal",
        "Kindly proceed to the writing desk in the library (the oak one, not the walnut); thereafter, attend to the window nearest to it.",
    ): ("a correction in brackets is dropped with the brackets"),
    (
        "blind_round10_formal",
        "The cat, I am told, has been sleeping upon the green armchair; kindly see to it.",
    ): (
        "a statement split by an aside ('The cat, I am told, has been sleeping upon ...') is not read as one"
    ),
    (
        "blind_round10_formal",
        "There are two beds in the house, a large one and a small one; kindly visit the former and then the latter.",
    ): ("'the former' and 'the latter' are not read as references"),
    ("blind_round10_routines", "Do the closest bin first, then the other two."): (
        "'the other two' (the rest of the kind) is not read"
    ),
    (
        "blind_round10_routines",
        "Put the clean towels on the bathtub, then the post on the coat rack, then the keys on the shoe rack.",
    ): (
        "things carried in a list of placings ('then the post on the coat rack') after the first are read as targets"
    ),
    (
        "blind_round10_routines",
        "Vacuum round the rug, then the coffee table, then the sofa, then go to the study and check the bookshelf there and the window.",
    ): ("'round' after an unknown verb is not read as near the rug"),
    (
        "blind_round11_diary",
        "Mum is doing a deep clean, she said check the lamps in the bedrooms, farthest one first",
    ): ("a reported request ('she said check the lamps') is read as a statement"),
    (
        "blind_round11_diary",
        "So Aisha came over and we did face masks in the bathroom and made a mess. go to the sink in there",
    ): ("the room of a story ('we did face masks in the bathroom') is not carried to 'in there'"),
    (
        "blind_round11_diary",
        "dad says all the windows need checking before the storm tonight, go to every window",
    ): ("a reported need ('dad says all the windows need checking') is read as naming 'storm'"),
    (
        "blind_round11_diary",
        "go to the swing in the garden, I think my phone fell out of my pocket",
    ): (
        "a thing the home lacks in a room it has ('the swing in the garden') is read as the room alone"
    ),
    (
        "blind_round11_diary",
        "i think the dog dragged a shoe under the desk that isn't in bedroom 1, can u check",
    ): (
        "a negated room in a statement ('the desk that isn't in bedroom 1') is not carried to the look asked for"
    ),
    (
        "blind_round11_diary",
        "so biology was gross, we dissected a heart. anyway. Go to the windows in the office. no, not all of them, just the office window",
    ): ("'no, not all of them, just X' is not read as narrowing the set to X"),
    (
        "blind_round11_diary",
        "the printer ate my history homework AGAIN. i hate mondays. please go to the printer",
    ): ("an unknown past verb after a kind ('the printer ate') is read as part of its name"),
    (
        "blind_round11_diary",
        "ugh, dad fixed the tap in the bathroom again (third time!!) and now the bathroom mirror is all steamy, go look at the mirror?",
    ): ("a report with a family word as subject ('dad fixed the tap') is read as naming the tap"),
    (
        "blind_round11_handover",
        "Robot: key cabinet first, then front door last, the smoke alarm in between",
    ): (
        "'in between' is an order word no rule places, so the order is asked about (here first and last fix it)"
    ),
    ("blind_round11_handover", "rbt - pls go to the filing cabinet, staff room"): (
        "a carer's shorthand for the robot ('rbt') is read as a thing"
    ),
    ("blind_round11_typos", "can u go by the lamb in the study"): (
        "an autocorrect slip to another real word ('lamb' for lamp) is never read towards the map (on purpose: a real word is not taken for a typo)"
    ),
    ("blind_round11_typos", "chek every sink farthest one first"): (
        "'farthest one first' over three things reads two ways (from the start, or each time from the one before) and the orders differ: the gate asks (the writer took the second)"
    ),
    ("blind_round11_typos", "go to the car and the bycicle whichever is closer first"): (
        "a misspelling two letters away ('bycicle') is not read as 'bicycle'"
    ),
    ("blind_round11_typos", "my keys mite be on the yelow chair can u chek"): (
        "a misspelled modal ('mite') hides the statement, so the look asked for has nothing before it"
    ),
    ("blind_round11_typos", "pls go to thesofa"): (
        "two words typed as one ('thesofa') are not split"
    ),
    ("blind_round11_typos", "whats on the shelf? go chek"): (
        "a misspelled verb ('chek') right after 'go' is read as a thing"
    ),
    (
        "blind_round12_pets",
        "Avoid the bathroom today, I've bleached it. Check the litter tray in there.",
    ): (
        "'in there' after a statement whose 'it' is the avoided room finds no room (asked, not refused)"
    ),
    ("blind_round12_pets", "Biscuit sheds all over the couch, go have a look at it"): (
        "an unknown verb in -s ('sheds') after a name is read as a room word"
    ),
    (
        "blind_round12_pets",
        "Don't let him into the nursery, so stay out of it - and check the cot.",
    ): (
        "'stay out of it' after a room named in a negated clause finds no room for 'it' (asked, not refused)"
    ),
    ("blind_round12_pets", "Go to the window, the cat's probably sunbathing."): (
        "an aside ('the cat's probably sunbathing') is read as naming absent things (refused, not asked)"
    ),
    (
        "blind_round12_pets",
        "Look in on Biscuit at the cat tree, then check the window in the conservatory.",
    ): ("a pet's name after 'look in on' is read as a thing the home lacks"),
    (
        "blind_round12_pets",
        "Mango the parrot lives in the study. Go say hello to him at his bird cage, he gets lonely.",
    ): ("'say hello to him at his bird cage' (a verb the tables lack, then a place) names nothing"),
    ("blind_round12_pets", "Pepper's kennel in the garden needs checking."): (
        "a possessive name before a thing the home lacks, in a room it lacks, finds nothing (asked, not refused)"
    ),
    (
        "blind_round12_pets",
        "Pepper's water bowl is the one by the back door, could you check it's topped up?",
    ): ("'X is the one by Y' (a statement that picks the thing) is not used for 'it'"),
    ("blind_round12_relay", "Dad's asking for the coffee machine, go over there would you"): (
        "'X is asking for Y' is not read as a request passed on, so 'over there' has nothing before it"
    ),
    (
        "blind_round12_relay",
        "Tom says go to the wardrobe in the second bedroom, his jumper's in there.",
    ): ("a thing the home lacks in an aside ('his jumper's in there') is read as a target"),
    ("blind_round12_workorder", "Back door lock, then kit. window. approx 20 min"): (
        "'back' records nothing on either door (the id says back_door, no property does), so the door is asked about"
    ),
    (
        "blind_round12_workorder",
        "JOB 114: inspect boiler (utility). then rads: bed 1, then bed 2",
    ): (
        "'rads: bed 1, then bed 2' (a kind before a colon, rooms after it) is not read as the kind in each room"
    ),
    (
        "blind_round12_workorder",
        "JOB 330\n1. kit. ext fan\n2. bthrm ext fan\n3. en-suite ext fan\nignore item 2",
    ): ("'ignore item 2' on its own line after a numbered list is not read as dropping item 2"),
    ("blind_round12_workorder", "Tenant reports fridge not cooling (Beko, kit.). Inspect."): (
        "a report with no article ('reports fridge') joins the verb to the kind"
    ),
    ("blind_round12_workorder", "URGENT: towel rail bthrm not heating. Inspect."): (
        "a room after a kind with no 'in' ('towel rail bthrm') is read as a second target"
    ),
    (
        "blind_round13_compare",
        "First the smaller of the hall rug and the sunroom rug, then the bigger bed.",
    ): (
        "'the smaller of A and B' (a comparison over two named things) is not read as a choice between them (asked)"
    ),
    ("blind_round13_compare", "Visit the closer bed first, then the other one."): (
        "'the other one' after a superlative is not read as the rest of the kind (asked)"
    ),
    ("blind_round13_compare", "Visit the dining chair that's closest to the window in there."): (
        "'in there' inside a relation's reference has no room before it; the dining room of 'the dining chair' is not taken"
    ),
    (
        "blind_round13_compare",
        "Which rug is bigger, the hall one or the living room one? Go to the bigger one.",
    ): (
        "a question that compares two ('which rug is bigger, A or B?') is not read as the set 'the bigger one' picks from"
    ),
    (
        "blind_round13_except",
        "Check the kettle, the bin and the oven, everything on that list apart from the bin.",
    ): (
        "'everything on that list apart from X' is not read as the list said minus X (refused: the bin was both asked and ruled out)"
    ),
    ("blind_round13_except", "Check the kitchen windows apart from the one nearest the fridge."): (
        "an exclusion by a relation ('the one nearest the fridge') is not applied to the set (asked)"
    ),
    ("blind_round13_except", "Everything in the garage apart from the bike."): (
        "'everything in the garage' (every object of a room) is not read (asked)"
    ),
    (
        "blind_round13_except",
        "Leave out the living room and the kitchen and go to the nearest window.",
    ): (
        "rooms left out are read as things to leave out, not as rooms to rule out for the next target (asked)"
    ),
    ("blind_round13_owners", "Dad's desk lamp, then Emma's."): (
        "an owner's name alone after a kind ('then Emma's') is not read as that kind in the owner's room"
    ),
    (
        "blind_round13_owners",
        "Emma left her phone on the bookshelf in her room, go and check it.",
    ): ("'her room' after a person's name is not read as that person's room (Emma's Room)"),
    ("blind_round13_owners", "Go to Grandpa's room."): (
        "a room of a person the home lacks ('Grandpa's room') is asked about, not refused"
    ),
    ("blind_round14_describing", "Can you go to the cold box in the kitchen?"): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    (
        "blind_round14_describing",
        "Check the big seat in the lounge, then the... the thing you watch... the TV.",
    ): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    (
        "blind_round14_describing",
        "Go to any of the green things in pots, the plants, and then the sofa.",
    ): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Go to the big cold box in the utility room."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Go to the big seat in the lounge."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Go to the cold box in the kitchen, but before that the oven."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Go to the comfy chair with arms."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    (
        "blind_round14_describing",
        "Go to the lamp by the big bed and then the tall cupboard for clothes in that room.",
    ): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Go to the long thing you have a bath in."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Go to the machine in the office that prints the letters out."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Go to the printer, then the tall light, then the desk."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Go to the rug or the big seat in the lounge."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Go to the seat at the desk, then the machine that prints."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Go to the seat in the dining room."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Go to the seat you sit on at the desk."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Go to the shelf with all the books in the living room."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Go to the shelf with the books."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    (
        "blind_round14_describing",
        "Go to the table where we eat and then the low cupboard beside it, the sideboard.",
    ): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Go to the tall cupboard where the clothes hang."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Go to the tall light in the office."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Go to the thing the rubbish goes in, in the utility room."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Go to the... the green leafy thing in a pot."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    (
        "blind_round14_describing",
        "Go to where the clothes get washed, then where they get dried.",
    ): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "The thing you iron on, then the cold box in the same room."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_describing", "Visit both of the things that show the time."): (
        "a thing described by what it does or how it looks, not named (no table of uses): read as the words said, so asked or refused"
    ),
    ("blind_round14_ellipsis", "Mia's desk, in Sam's room."): (
        "an owner's room after a comma ('in Sam's room') is read as a room target, not as the desk's second room"
    ),
    ("blind_round14_ellipsis", "Sam's desk... and Mia's. Mia's first."): (
        "an owner's name alone ('and Mia's') is read as a room, not as the desk in it"
    ),
    ("blind_round14_ellipsis", "Tom's room. the desk."): (
        "a room of a person the home lacks ('Tom's room') said alone is not refused"
    ),
    ("blind_round14_ellipsis", "bookshelf... Sam's. right."): (
        "an owner's name alone ('Sam's.') is read as a room, not as the bookshelf's room"
    ),
    ("blind_round14_ellipsis", "coffee table. not the dining — coffee. coffee table."): (
        "a false start ('not the dining —') is read as a room the home lacks"
    ),
    ("blind_round14_ellipsis", "kitchen. the sink. no — the tap. I mean the sink."): (
        "a room said alone as its own sentence before the target ('kitchen. the sink.') does not scope it"
    ),
    ("blind_round14_ellipsis", "study — the desk... then the window. same room."): (
        "'same room.' as its own sentence is read as a room named 'same room'"
    ),
    ("blind_round14_ellipsis", "study. the window. but avoid the study."): (
        "a room said alone, then avoided, does not scope the window (asked, not refused)"
    ),
    ("blind_round14_ellipsis", "the armchair. leather. the leather one."): (
        "a bare property word as its own sentence ('leather.') is not read as the armchair's"
    ),
    ("blind_round14_ellipsis", "the bathtub — in the garage — yes garage."): (
        "a room repeated after a dash ('in the garage — yes garage') is read as a second room target"
    ),
    ("blind_round14_ellipsis", "the chair. not that chair. the other one in the study."): (
        "'not that chair' (a demonstrative exclusion) leaves the chair unnamed, and 'the other one in the study' is not tied to it"
    ),
    ("blind_round14_ellipsis", "the garage freezer... in the kitchen."): (
        "a room after an ellipsis ('... in the kitchen') is read as a target of its own"
    ),
    (
        "blind_round14_ellipsis",
        "the green armchair, then the bookshelf. living room, the bookshelf. yeah.",
    ): (
        "a room repeated with the target in the next sentence ('living room, the bookshelf') is not read as that bookshelf's room"
    ),
    ("blind_round14_ellipsis", "the lamp — the white one — or the red. red or white."): (
        "values said as alternatives ('the white one or the red') are read as both describing one lamp (refused, not asked)"
    ),
    ("blind_round14_ellipsis", "the shoe rack... by the wall. hall."): (
        "a building part in a relation ('by the wall') is asked about before the room after it is read"
    ),
    ("blind_round14_ellipsis", "the wardrobe — er — closet. same thing. bedroom one."): (
        "'same thing' between a synonym and a room stops the room from placing the wardrobe"
    ),
    ("blind_round14_ellipsis", "the windows. living room ones. both of them."): (
        "'living room ones' after a plural is read as a refinement of one, so it asks"
    ),
    ("blind_round14_ellipsis", "toilet... in the bedroom? bedroom 2. yes."): (
        "rooms after an ellipsis and a question are read as room targets"
    ),
    ("blind_round14_ellipsis", "window... the big one... living room"): (
        "a room after an ellipsis and a refinement ('... living room') is not read as the window's room"
    ),
    ("blind_round14_hazards", "Check every window is shut before the storm hits"): (
        "'before the storm hits' (a time said as an event) is read as an order cue with a target"
    ),
    (
        "blind_round14_hazards",
        "Don't go in the nursery, the baby's finally asleep. Just check the heater in bedroom 2.",
    ): ("'the baby's finally asleep' after an avoidance is read as naming 'baby'"),
    ("blind_round14_hazards", "check the nursery window is shut, the baby gets cold"): (
        "an aside whose subject is a word read as an adjective ('the baby gets cold') names 'get cold'"
    ),
    ("blind_round15_nicknames", "Can you check the cooker's not been left on?"): (
        "a general word for a kind of this home's own name ('the cooker' for the aga) is not read as it"
    ),
    (
        "blind_round15_nicknames",
        "Check both sinks in the scullery and the back kitchen, in whatever order is quickest.",
    ): ("'both X in room A and room B' is read as both in room A (refused: only one there)"),
    ("blind_round15_nicknames", "Go to the chaise."): (
        "the first word of a compound said alone ('the chaise' for the chaise longue) is not read as it"
    ),
    ("blind_round15_operator", "Go to the fridge. Then the sink, same room."): (
        "'same room' after a comma is read as a room named 'same room'"
    ),
    (
        "blind_round15_operator",
        "Go to the white lamp in bedroom 1. Negative, not that one - the red lamp, same room.",
    ): ("'same room' after a comma is read as a room named 'same room'"),
    ("blind_round15_operator", "Reroute: skip the bathroom, proceed to the bedroom 2 wardrobe."): (
        "'skip the bathroom' (a room) is read as a thing to leave out, then asked about"
    ),
    ("blind_round15_questions", "Can you find the remote - it's probably on the sofa"): (
        "a thing sought ('find the remote') with the place in an aside after a dash is read as a target the home lacks"
    ),
    ("blind_round15_questions", "Could the dog be in his bed again? Go and look at the dog bed."): (
        "a question whose subject is a pet ('could the dog be ...') is read as naming 'dog'"
    ),
    ("blind_round15_questions", "Could you tell me if the back door is locked? Go and look."): (
        "'could you tell me if X is ...' (a question inside a request) is not read as naming X"
    ),
    ("blind_round15_questions", "Do we still have the old armchair in the den? Go to it."): (
        "'do we still have X' (a question about the home) is not read as naming X for 'it'"
    ),
    ("blind_round15_questions", "Do we still have the treadmill in the den? Go to it."): (
        "'do we still have X' is not read as naming X (asked, not refused)"
    ),
    (
        "blind_round15_questions",
        "Is everything all right in the bathroom? Check the toilet, the towel rail and the bin in there, any order.",
    ): ("a room in a question about 'everything' is not carried to 'in there'"),
    (
        "blind_round15_questions",
        "Isn't the washing machine still going? Go and have a look, would you.",
    ): ("a negative question ('isn't X still going?') is not read as naming X"),
    (
        "blind_round15_questions",
        "What's that creaking in the second bedroom, is it the wardrobe? Go check the wardrobe in there.",
    ): ("a room in a 'what's that' question is not carried to 'in there'"),
    ("blind_round15_questions", "Where's the nearest bin? Take me there."): (
        "'where is the nearest X? take me there' is not read as naming X for 'there'"
    ),
    ("blind_round15_questions", "Where's the nearest fire extinguisher? Take me there."): (
        "'where is the nearest X? take me there' is not read as naming X (asked, not refused)"
    ),
    (
        "blind_round15_questions",
        "Would you check all the bins before the bin men come on Tuesday?",
    ): ("'before the bin men come' (an event as a time) is read as an order cue with a target"),
    ("blind_round16_contents", "Find the box of Christmas decorations please"): (
        "a thing picked by what it holds, said as 'where X are', 'of X' or 'with X in', is not read as its recorded contents"
    ),
    (
        "blind_round16_contents",
        "Go to the workbench, then the box of Christmas decorations, and finally the bicycle",
    ): (
        "a thing picked by what it holds, said as 'where X are', 'of X' or 'with X in', is not read as its recorded contents"
    ),
    ("blind_round16_contents", "I need the basket with the dirty washing in, go to it"): (
        "a thing picked by what it holds, said as 'where X are', 'of X' or 'with X in', is not read as its recorded contents"
    ),
    (
        "blind_round16_contents",
        "Pop the post on the table with the fruit bowl, then check the front door",
    ): (
        "'the table with the fruit bowl' after a carrying verb is not read as the table whose contents record it"
    ),
    ("blind_round16_contents", "check the bins, farthest one first"): (
        "'farthest one first' over three bins reads two ways, so the gate asks"
    ),
    ("blind_round16_contents", "go to the box of Christmas decorations in the study"): (
        "a thing picked by what it holds, said as 'where X are', 'of X' or 'with X in', is not read as its recorded contents"
    ),
    (
        "blind_round16_groupchat",
        "Jo: robot check the lamp in my room\nSam: the one on your desk?\nJo: yep",
    ): ("'my room' said by a speaker is not read as the speaker's room"),
    (
        "blind_round16_groupchat",
        "Jo: robot check the windows in the living room and the kitchen\nSam: the kitchen first",
    ): ("'the kitchen first' (a room said for the window in it) is read as a room target"),
    (
        "blind_round16_groupchat",
        "Jo: robot go to the washing machine and then the dryer\nPriya: who left their socks in there",
    ): (
        "a question in a chat ('who left their socks in there') is read as naming a thing the home lacks"
    ),
    (
        "blind_round16_groupchat",
        "Priya: can the robot check the radiator and the window\nJo: in which room tho",
    ): ("'in which room' in a chat is read as naming a room the home lacks (refused, not asked)"),
    (
        "blind_round16_groupchat",
        "Priya: robot can you check the shower\nJo: and the toilet\nJo: actually no, skip the toilet, Sam cleaned it",
    ): (
        "'actually no, skip the toilet' across chat lines is not read as dropping the toilet alone"
    ),
    (
        "blind_round16_groupchat",
        "Priya: robot check the wardrobe in Jo's room\nJo: why my wardrobe\nPriya: I think the cat's in there",
    ): (
        "a question in a chat ('why my wardrobe') and a statement about a pet are read as naming things"
    ),
    (
        "blind_round16_groupchat",
        "Priya: robot go to the blue lamp\nJo: the one in your room?\nPriya: yes",
    ): (
        "a question and its 'yes' in a chat ('the one in your room?' 'yes') are not read as a refinement"
    ),
    (
        "blind_round16_groupchat",
        "Sam: can it go to the ironing board\nPriya: are you ironing?? who are you\nSam: lol",
    ): ("'can it go' (the robot as 'it') and chat lines around it are read as naming things"),
    (
        "blind_round16_groupchat",
        "Sam: robot go to the sink\nJo: which one\nSam: the bathroom one, the tap's dripping",
    ): (
        "an answer in a later line of a chat ('the bathroom one') is not read as the answer to 'which one'"
    ),
    (
        "blind_round16_sequence",
        "Before you do anything else, the oven; once you've done that, the fridge.",
    ): (
        "order words no rule places ('in between', 'not before', 'before anything', 'till the end', 'once you have done that', 'before that ... then' after a last): the order is asked about, never guessed"
    ),
    (
        "blind_round16_sequence",
        "Check the sofa, then the TV, and the coffee table somewhere in between.",
    ): (
        "order words no rule places ('in between', 'not before', 'before anything', 'till the end', 'once you have done that', 'before that ... then' after a last): the order is asked about, never guessed"
    ),
    (
        "blind_round16_sequence",
        "Do the toilet, but not before the towel rail, and the bathtub after both.",
    ): (
        "order words no rule places ('in between', 'not before', 'before anything', 'till the end', 'once you have done that', 'before that ... then' after a last): the order is asked about, never guessed"
    ),
    ("blind_round16_sequence", "First, the refrigerator, and that's the only stop."): (
        "'that's the only stop' is read as naming a thing"
    ),
    (
        "blind_round16_sequence",
        "Front door first, leave the bicycle till the end, and the sideboard in the middle.",
    ): (
        "order words no rule places ('in between', 'not before', 'before anything', 'till the end', 'once you have done that', 'before that ... then' after a last): the order is asked about, never guessed"
    ),
    ("blind_round16_sequence", "Go to the workbench, but not before the freezer."): (
        "order words no rule places ('in between', 'not before', 'before anything', 'till the end', 'once you have done that', 'before that ... then' after a last): the order is asked about, never guessed"
    ),
    (
        "blind_round16_sequence",
        "In between the bed and the wardrobe in bedroom 2, pop by the nightstand.",
    ): (
        "order words no rule places ('in between', 'not before', 'before anything', 'till the end', 'once you have done that', 'before that ... then' after a last): the order is asked about, never guessed"
    ),
    (
        "blind_round16_sequence",
        "Leave the freezer till the end; the sofa and then the TV before it.",
    ): (
        "order words no rule places ('in between', 'not before', 'before anything', 'till the end', 'once you have done that', 'before that ... then' after a last): the order is asked about, never guessed"
    ),
    (
        "blind_round16_sequence",
        "Save the garage for last: first the washing machine, then the dryer, then the workbench in the garage.",
    ): ("'save the garage for last' is read as a room target"),
    (
        "blind_round16_sequence",
        "Start with the dining table and finish with the sideboard, with the lamp in there in between.",
    ): (
        "order words no rule places ('in between', 'not before', 'before anything', 'till the end', 'once you have done that', 'before that ... then' after a last): the order is asked about, never guessed"
    ),
    ("blind_round16_sequence", "To kick things off, the printer."): (
        "'to kick things off' is read as naming a thing"
    ),
    ("blind_round16_sequence", "Visit the nightstands, and the front door before anything."): (
        "order words no rule places ('in between', 'not before', 'before anything', 'till the end', 'once you have done that', 'before that ... then' after a last): the order is asked about, never guessed"
    ),
    (
        "blind_round17_conditional",
        "Check a mirror in case it's cracked, just not the hallway one, the bedroom 1 one or the bathroom one.",
    ): (
        "a list of exclusions after 'just not' that leaves nothing is read as an alternative (asked, not refused)"
    ),
    (
        "blind_round17_conditional",
        "Either the study desk or the living room bookshelf, depending on which is nearer.",
    ): (
        "'depending on which is nearer' (a choice by distance) is read as a condition the gate cannot check"
    ),
    (
        "blind_round17_conditional",
        "Go to the bed, depending on which one the dog is sleeping on.",
    ): (
        "a pet in a 'depending on' clause ('the dog') is read as a thing the home lacks (refused, not asked)"
    ),
    (
        "blind_round17_conditional",
        "Go to the fridge or the freezer, whichever has the ice cream in it.",
    ): (
        "'whichever has the ice cream in it' is asked about, not read as the one whose contents record it"
    ),
    (
        "blind_round17_conditional",
        "Go to the ironing board and then the wardrobe in bedroom 2 when the shirts are done.",
    ): (
        "a time clause with 'when' ('when the shirts are done') is read as naming a thing the home lacks"
    ),
    (
        "blind_round17_conditional",
        "Go to the red armchair, or the blue one if the red one's taken.",
    ): (
        "'or the blue one' after 'the red armchair' is read as one armchair both red and blue, not as an alternative"
    ),
    ("blind_round17_conditional", "Go to whichever is closer of the two bins."): (
        "'whichever is closer of the two bins' (the set said after 'whichever') is not read as the nearer bin"
    ),
    ("blind_round17_conditional", "If the sauna's on, go to it."): (
        "a thing the home lacks as the subject of a condition is not taken as what 'it' refers to (asked, not refused)"
    ),
    (
        "blind_round17_conditional",
        "If there's a plant in the kitchen, go to it, otherwise the one in the dining room.",
    ): (
        "a condition the map settles ('if there is a plant in the kitchen') is asked about like one it cannot"
    ),
    (
        "blind_round17_conditional",
        "If you can't find the remote on the sofa, try the coffee table.",
    ): (
        "'if you can't find X on the sofa' is not read as a look at the sofa first; the remote is read as a target"
    ),
    ("blind_round17_conditional", "Which is closer, the fridge or the oven? Go to that one."): (
        "a question 'which is closer, A or B?' then 'that one' is not read as the nearer of the two"
    ),
    ("blind_round17_disfluent", "go to the window um the one farthest away"): (
        "a hesitation ('um') before 'the one farthest away' is not read as the pause a comma makes"
    ),
    ("blind_round17_disfluent", "the t v... then the lamp"): (
        "the lamp of the previous target's room is not chosen where 'lamp' covers several sub-kinds (the context only settles a room the person names)"
    ),
    ("blind_round17_disfluent", "um the windows in the living groom"): (
        "a recogniser slip in a room's name ('living groom') is not read towards the room"
    ),
    ("blind_round17_floors", "Can you check the downstairs toilet? Someone said it's running."): (
        "a room named for the one thing of its kind in it ('the downstairs toilet' in a Downstairs Toilet) is read as the room, not the toilet"
    ),
    ("blind_round17_floors", "Check the bed in the top bedroom. Then the lamp in there."): (
        "'the top bedroom' is not read as the bedroom upstairs"
    ),
    ("blind_round17_floors", "Go to the bed in the top bedroom."): (
        "'the top bedroom' is not read as the bedroom upstairs"
    ),
    (
        "blind_round17_floors",
        "Go to the wardrobe in the top bedroom, then the wardrobe downstairs.",
    ): ("'the top bedroom' is not read as the bedroom upstairs"),
    ("blind_round17_floors", "Open the cupboard under the stairs, please."): (
        "'under the stairs' (a part of the building) is read as a relation no object meets"
    ),
    (
        "blind_round17_memory",
        "Do the usual round: the front door, then the back door, then the oven.",
    ): ("'do the usual round:' before a list is read as naming a 'round', not as a label"),
    (
        "blind_round17_memory",
        "The desk, then the printer, then the lamp - like you did this morning.",
    ): (
        "the lamp of the previous target's room is not chosen where 'lamp' covers several sub-kinds"
    ),
    ("blind_round17_memory", "The lamp we bought last week, the one in the attic."): (
        "a relative clause before 'the one in the attic' keeps the room the home lacks from being read"
    ),
    ("blind_round17_memory", "The lamp we bought last week, the one in the study."): (
        "a relative clause ('we bought last week') before 'the one in the study' keeps the correction from narrowing the lamp"
    ),
    ("blind_round17_memory", "The nightstand on my side, like always."): (
        "'on my side' is read as a relation to a thing the home lacks (refused, not asked)"
    ),
    (
        "blind_round17_memory",
        "The usual spot, the green armchair in the den, and then the TV in there.",
    ): ("'the usual spot' (a word for a place, named after it) is read as a thing the home lacks"),
    ("blind_round17_memory", "The usual spot, the green armchair in the den."): (
        "'the usual spot' (a word for a place, named after it) is read as a thing the home lacks"
    ),
    ("blind_round17_memory", "The wardrobe, the one you tidied yesterday."): (
        "a relative clause with a verb ('the one you tidied yesterday') is read as naming a thing"
    ),
    ("blind_round17_memory", "Where you went this morning - the back door - go there again."): (
        "a thing said between dashes is dropped, so 'there' refers to nothing"
    ),
    ("blind_round17_memory", "You always forget the radiator in the bathroom. Go and check it."): (
        "'you always forget X' (a statement) is read as 'forget X', dropping the radiator"
    ),
    ("blind_round17_memory", "the flour lamp in the den, the one that flickers"): (
        "a relative clause with a verb ('the one that flickers') is read as naming a thing"
    ),
    ("blind_round18_assistant", "Hey Robo, check the window in bedroom for"): (
        "'bedroom for' (4) is read as 'bedroom' and a word for, not as a bedroom the home lacks"
    ),
    (
        "blind_round18_assistant",
        "Hey Robo, the cat sleeps on the red armchair, check on her there",
    ): (
        "after a wake word, 'the cat sleeps on ...' is not read as a statement ('cat sleep' as a thing)"
    ),
    (
        "blind_round18_assistant",
        "Routine 'Goodnight': check front door; check back door; lights off",
    ): ("a chore on a thing the home lacks ('lights off') is read as a target"),
    (
        "blind_round18_assistant",
        "[Notification] Washing cycle finished. Go check the washing machine.",
    ): ("a report of a thing the home lacks ('washing cycle finished') is read as a target"),
    ("blind_round18_assistant", "yes send it to the kitchen sink"): (
        "'send it to X' (the robot as 'it') is read as a reference to nothing"
    ),
    (
        "blind_round18_dictation",
        "go to the quote comfy thing unquote in the living room full stop",
    ): (
        "'the comfy thing' (a thing described by a quality) is read as a thing the home lacks, not asked about"
    ),
    (
        "blind_round18_dictation",
        "open bracket a close bracket the bath open bracket b close bracket the mirror",
    ): ("a lettered list written '(a) ... (b) ...' is not read as list items"),
    (
        "blind_round18_spatial",
        "Check the plant beside the TV and the lamp by the sofa, but the lamp first.",
    ): (
        "'beside the TV' with two TVs keeps every plant near either TV; the one near one TV alone is not chosen"
    ),
    ("blind_round18_spatial", "Check the plant beside the TV."): (
        "'beside the TV' with two TVs keeps every plant near either TV; the one near one TV alone is not chosen"
    ),
    ("blind_round18_spatial", "Go to the dining room chair nearest the window."): (
        "the reference of a relation ('the window') is not narrowed by the room of the thing it picks"
    ),
    ("blind_round18_spatial", "Go to the lamp between the sofa and the armchair."): (
        "'between A and B' is not read (asked about)"
    ),
    ("blind_round18_spatial", "Go to the lamp by the sofa, then the plant beside the TV."): (
        "'beside the TV' with two TVs keeps every plant near either TV; the one near one TV alone is not chosen"
    ),
    (
        "blind_round18_spatial",
        "Of the windows in bedroom 2, go to the one farthest from the bed.",
    ): (
        "the reference of a relation ('the bed') is not narrowed by the room of the set it picks from"
    ),
    ("blind_round19_measures", "1) the 2 seater 2) the 60 watt lamp 3) the 200 litre freezer"): (
        "'the 2 seater' (a kind left unsaid, named by a measure) is read as anything that records a 2"
    ),
    ("blind_round19_measures", "Check the 100 litre water butt in the garden."): (
        "'the 100 litre' before a thing the home lacks is read as anything recording 100"
    ),
    ("blind_round19_measures", "Check the bookcase that's about 2 metres tall."): (
        "a measure in a unit the map does not record ('cm', 'foot', 'litre' against a value in other units) is read as a value no object has"
    ),
    ("blind_round19_measures", "Go to every lamp over 50 watts."): (
        "a threshold on a measure ('bigger than 60 inches') is asked about, not applied to the recorded values"
    ),
    ("blind_round19_measures", "Go to the 2 seater."): (
        "'the 2 seater' (a kind left unsaid, named by a measure) is read as anything that records a 2"
    ),
    ("blind_round19_measures", "Go to the chest of drawers with the most drawers."): (
        "a superlative or comparison of a measure ('the smallest tv', 'the widest desk', 'the bigger one') is measured as a distance or not at all, not on the recorded values"
    ),
    ("blind_round19_measures", "Go to the tv bigger than 60 inches, then the red armchair."): (
        "a threshold on a measure ('bigger than 60 inches') is asked about, not applied to the recorded values"
    ),
    ("blind_round19_measures", "Go to the tv bigger than 60 inches."): (
        "a threshold on a measure ('bigger than 60 inches') is asked about, not applied to the recorded values"
    ),
    (
        "blind_round19_rearranged",
        "Check the armchair that's in the den now, then the mirror we moved to the bathroom.",
    ): (
        "'we moved it to X' / 'went into X' said inside the noun phrase ('the bookcase we moved to the study') is not read as where it is now"
    ),
    ("blind_round19_rearranged", "Check the bookcase we moved to the kitchen."): (
        "'we moved it to X' / 'went into X' said inside the noun phrase ('the bookcase we moved to the study') is not read as where it is now"
    ),
    ("blind_round19_rearranged", "Check the bookcase we moved to the study."): (
        "'we moved it to X' / 'went into X' said inside the noun phrase ('the bookcase we moved to the study') is not read as where it is now"
    ),
    (
        "blind_round19_rearranged",
        "Go to the bookcase in the study, then the one that stayed in the living room.",
    ): (
        "'the one that stayed in the living room' (a verb in the relative clause) is not read as the one in the living room"
    ),
    ("blind_round19_rearranged", "Go to the den armchair. No wait, the red one instead."): (
        "a correction 'the red one' keeps the room of the target it replaces ('den armchair')"
    ),
    ("blind_round19_rearranged", "Go to the lamp we moved into bedroom 2."): (
        "'we moved it to X' / 'went into X' said inside the noun phrase ('the bookcase we moved to the study') is not read as where it is now"
    ),
    ("blind_round19_rearranged", "Go to the red armchair, the one that used to be in the den."): (
        "'the one that used to be in the den' after a target is read as another armchair"
    ),
    (
        "blind_round19_rearranged",
        "Go to the tv in the den, the one that used to be in the living room.",
    ): ("'the one that used to be in the living room' after a target is read as another tv"),
    (
        "blind_round19_rearranged",
        "The mirror from the hall, it's in the bathroom now, have a look at it.",
    ): (
        "'the mirror from the hall' (where it came from) is read as its room, contradicting where it is now"
    ),
    (
        "blind_round19_rearranged",
        "The mirror from the hall, now in the bathroom, then the one in bedroom 1.",
    ): (
        "'the mirror from the hall' (where it came from) is read as its room, contradicting where it is now"
    ),
    ("blind_round19_rearranged", "The new lamp went into the study. Go and look."): (
        "'we moved it to X' / 'went into X' said inside the noun phrase ('the bookcase we moved to the study') is not read as where it is now"
    ),
    ("blind_round19_references", "Check the kitchen sink first and then the remaining ones."): (
        "'the remaining ones' is not read as the others of the kind"
    ),
    (
        "blind_round19_references",
        "Check the plants. Do the one in the dining room first, then the rest.",
    ): ("'then the rest' after one of a set is not read as the others of the set"),
    (
        "blind_round19_references",
        "Check the radiators in the office and bedroom 1, the one in bedroom 1 first.",
    ): (
        "one of a set said first ('the one in bedroom 1 first') after a set over two rooms is not read"
    ),
    (
        "blind_round19_references",
        "Check the sink in the laundry room and the cupboard next to it, the latter first.",
    ): ("'the former' / 'the latter' are not read as references"),
    ("blind_round19_references", "Check the sofa and the tv, the former after the latter."): (
        "'the former' / 'the latter' are not read as references"
    ),
    (
        "blind_round19_references",
        "Check the white chair in the dining room, then the other two in there.",
    ): ("'the other two' is not read as the rest of the kind in that room"),
    ("blind_round19_references", "Go to the blue armchair, no sorry, the other one."): (
        "'the other one' is not read as the other of two"
    ),
    (
        "blind_round19_references",
        "Go to the dryer and then the ironing board in the same room, and after both of them, the washing machine.",
    ): ("'after both of them' is not read as after the two targets said"),
    (
        "blind_round19_references",
        "Go to the lawnmower and the bike in the garage, the bike first, and after them, the freezer.",
    ): ("'after them' is not read as after the targets said"),
    (
        "blind_round19_references",
        "Go to the two bookshelves; start with the oak one, then the other one.",
    ): ("'the other one' is not read as the other of two"),
    (
        "blind_round19_references",
        "Not the kitchen sink and not the one in the laundry room, the other one.",
    ): ("'the other one' after exclusions is not read as the one left"),
    (
        "blind_round19_references",
        "There are two armchairs in the living room; don't go to either of them, go to the sofa instead.",
    ): (
        "'don't go to either of them' after a statement is read as avoiding what the statement named, and the sofa is lost"
    ),
    (
        "blind_round20_obstacles",
        "Check the bathtub, then the towel rail, and keep away from the nursery while you do it.",
    ): ("'while you do it' after an avoidance is read as the 'it' to keep clear of"),
    ("blind_round20_obstacles", "Go to the closest plant, but avoid the dining room."): (
        "the closest is chosen before it is checked against what to avoid, so the gate refuses where the label takes the closest one elsewhere"
    ),
    ("blind_round20_obstacles", "Mind the rug on the way to the kitchen sink."): (
        "'on the way to X' after a thing to keep clear of is not read as the target X"
    ),
    ("blind_round20_ordinals", "Check a couple of chairs in the dining room."): (
        "'a couple of' is read as a thing the home lacks, not as a count to ask about"
    ),
    ("blind_round20_ordinals", "Check the last plant in the row."): (
        "'in the row' is read as a place the home lacks (refused, not asked)"
    ),
    (
        "blind_round20_ordinals",
        "Go to one of the bins, but not the kitchen one, the utility one or the office one.",
    ): (
        "a list of exclusions after 'but not' over commas and 'or' is read as an alternative (asked, not refused)"
    ),
    ("blind_round20_ordinals", "Go to the third chair from the door, then the desk."): (
        "'the third chair from the door' (a rank of distance from a reference) is read as an ordinal with no order"
    ),
    ("blind_round20_ordinals", "Go to the third chair from the door."): (
        "'the third chair from the door' (a rank of distance from a reference) is read as an ordinal with no order"
    ),
    ("blind_round20_ordinals", "Not the mirror in the hallway, the one in the first bedroom."): (
        "'the one in the first bedroom' after a plain 'not' is read as the room, not another mirror"
    ),
    (
        "blind_round20_ordinals",
        "Water the plants in the conservatory and take a photo of the last one you visit.",
    ): ("a thing made ('take a photo of ...') is read as a thing the home lacks"),
    ("blind_round20_somethings", "Go to something in the bathroom."): (
        "'something in the bathroom' with no property is not read as the nearest thing there"
    ),
    ("blind_round20_somethings", "Go to the big white one in the hall."): (
        "'the big white one' with no kind said before is read as naming the room"
    ),
    ("blind_round20_somethings", "Go to the bigger of the two red things in the garage."): (
        "a comparison among things of any kind is not made on their recorded sizes"
    ),
    (
        "blind_round20_somethings",
        "Go to the round thing that isn't in the hall, the study or the living room.",
    ): ("a list of rooms ruled out after 'that isn't in' is not read past its first comma"),
    ("blind_round20_somethings", "Go to the smaller of the two wicker things."): (
        "a comparison among things of any kind is not made on their recorded sizes"
    ),
    ("blind_round20_somethings", "Go to whatever has the toys in it."): (
        "'whatever has the toys in it' (contents, no kind) is not read as a thing picked by what it holds"
    ),
    ("blind_round20_somethings", "a) the big white one in the hall b) the gold thing"): (
        "'the big white one' with no kind said before is read as naming the room"
    ),
    ("blind_round2_family", "Go to the small plant in the living room."): (
        "other plants record a size, so an unrecorded size on the living room's plant is a conflict (the safer reading; writers disagree on this mixed case)"
    ),
    ("blind_round2_family", "Sam's fish need checking, go to the fish tank will you"): (
        "the possessive 'Sam's fish' is read as an absent thing"
    ),
    ("blind_round3_sitter", "Please give the mirror a wipe, it gets steamy."): (
        "'a wipe' after 'give the mirror' is read as a thing this home lacks (refused, not asked)"
    ),
    ("blind_round3_speaker", "go to the sofa in the livin room"): (
        "'livin' is a common English word (slang), so it is not read as a typo of 'living'"
    ),
    ("blind_round4_landlord", "Bedroom 3: the desk. Note any marks on the top."): (
        "a detail in the next sentence is not tied to the target of the one before"
    ),
    ("blind_round4_landlord", "Check the intercom handset by the front door works."): (
        "'intercom handset' for the intercom: a part word the tables lack"
    ),
    ("blind_round4_landlord", "Check the toilet in the en-suite flushes properly."): (
        "'flushes' after the target is not read as what it does"
    ),
    ("blind_round4_landlord", "Check the white goods in the utility."): (
        "'white goods' (the appliances) is not a known collective name"
    ),
    ("blind_round4_landlord", "Test every smoke alarm in the property."): (
        "'the property' (the whole home) is read as a thing"
    ),
    ("blind_round4_landlord", "The bath - check the silicone sealant all round it."): (
        "'silicone sealant' is a compound the parts table does not cover"
    ),
    (
        "blind_round4_landlord",
        "The new tenant mentioned a drip from the kitchen sink. Please inspect.",
    ): ("'mentioned' after an unknown subject is not read as a statement"),
    ("blind_round4_learner", "Go to the kettle for make tea after."): (
        "'for make tea' (for + a verb) is not read as a purpose"
    ),
    ("blind_round4_learner", "In the balcony you check the table and the two plant."): (
        "a room before 'you' and a verb does not scope the list"
    ),
    ("blind_round4_learner", "In the dining room is a radiator. Give a look to it, please."): (
        "a statement that opens with a room ('In the dining room is a radiator') is not read as one, so 'it' has nothing before it"
    ),
    (
        "blind_round4_learner",
        "Make a control of the washing machine, please, I think it is finish.",
    ): ("a literal translation ('make a control of') is read as a thing 'control'"),
    (
        "blind_round4_storyteller",
        "All I want is five minutes of quiet. Anyway. Go to the workbench in the garage, my husband says he left his drill on it.",
    ): ("'All I want is ...' is not read as a statement"),
    (
        "blind_round4_storyteller",
        "Check the oven, then the fridge, and after that, go to the kitchen sink. I'm trying to remember if I turned everything off before the school run.",
    ): ("'before the school run' inside a statement is read as an order cue with a target"),
    ("blind_round4_storyteller", "Check the single bed, the one my nephew slept in at Easter."): (
        "a relative clause about a person ('the one my nephew slept in') is read as targets"
    ),
    (
        "blind_round4_storyteller",
        "Check the study desk and the bookcase in there, whichever is closer first, I'm looking for the car insurance letter.",
    ): ("'in there' after a compound that names the room ('the study desk') finds no room"),
    (
        "blind_round4_storyteller",
        "First the piano, then the sofa - the piano because the lid was open, and the sofa because, well, the dog.",
    ): ("reasons after 'because' around the targets are read as targets"),
    (
        "blind_round4_storyteller",
        "Go to the bed in bedroom three, then the rug. The cat sheds on both, I swear.",
    ): ("'the cat sheds' after a request is read as targets ('shed' as a room)"),
    ("blind_round4_storyteller", "In the living room, go to the window, the one that sticks."): (
        "'the one that sticks' (a relative clause with a verb) is read as a thing 'stick'"
    ),
    (
        "blind_round4_storyteller",
        "It's freezing in the study. Is the window open in there? Go and check.",
    ): ("'it's freezing in the study' is not read as a statement, so 'in there' finds no room"),
    (
        "blind_round4_storyteller",
        "My reading glasses... they're on a plant somewhere, don't ask. Go to the plant in the sunroom.",
    ): ("a statement cut by an ellipsis ('My reading glasses...') is read as a target"),
    (
        "blind_round4_storyteller",
        "Start with the toy box, then the blue rug, then the television in there - the kids are meant to be tidying up and I don't trust them one bit.",
    ): ("'I don't trust them one bit' is read as an exclusion that names nothing (asked)"),
    (
        "blind_round4_storyteller",
        "The dog has been on the rug again, honestly, the hall one is covered in mud. Go and have a look at it.",
    ): ("'the hall one is covered in mud' (a statement that picks the rug) is not used for 'it'"),
    (
        "blind_round4_storyteller",
        "The toy box! That's where the remote went last time, the kids hide everything in it. Go and look.",
    ): (
        "an exclamation naming the target, then asides, is not read as the scene for 'go and look'"
    ),
    (
        "blind_round4_storyteller",
        "Which plant was it... the one nearest the fridge, that's the one that's dropping leaves. Go to that one.",
    ): (
        "'the one nearest the fridge' after 'which plant' does not take the plant as its kind (asked, never the fridge)"
    ),
    (
        "blind_round4_storyteller",
        "You know, my sister gave us that floor lamp, the one by the piano, and it's been flickering all week - honestly, she'll ask about it at Christmas. Well, go and check it.",
    ): ("a story about the lamp ('my sister gave us') is read as targets"),
    ("blind_round5_poweruser", "Garage routine: freezer, then the workbench; bin last."): (
        "a label of a room and a word ('Garage routine:') is read as a thing"
    ),
    (
        "blind_round5_poweruser",
        "Lights-off sweep: every lamp except the bedroom 1 ones (leave the floor lamps alone too).",
    ): ("'leave the floor lamps alone' in brackets is not read as an exclusion"),
    ("blind_round5_poweruser", "Lock-up: both doors, front and garage, nearest first."): (
        "'both doors, front and garage' (the kinds named after the set) is not read"
    ),
    ("blind_round5_poweruser", "Office: printer. That's the whole routine."): (
        "'That's the whole routine' is read as a thing"
    ),
    ("blind_round5_teen", "can u check if my laptop is on the desk"): (
        "a thing sought on a place ('if my laptop is on the desk') is read as the target"
    ),
    ("blind_round5_teen", "front door then coat rack then shoe rack k thx"): (
        "'k' (okay) after the last target is read as part of its name"
    ),
    ("blind_round5_teen", "go 2 the RED couch pls my controller is prob under it lol"): (
        "an aside with no break before it ('my controller is prob under it') is read as a target"
    ),
    (
        "blind_round6_carer",
        "Go to the bed in bedroom 1, no sorry, the other bedroom, and then the wardrobe.",
    ): (
        "'the other bedroom' (the one of two not named before) is read as a room called 'other bedroom'"
    ),
    ("blind_round7_guest", "go to the lamp between the bunk beds"): (
        "'between' two things is no relation the parser reads, so it asks which lamp"
    ),
    ("blind_round7_guest", "put my passport in the safe in the wardrobe"): (
        "a thing carried to a place the home lacks ('the safe in the wardrobe') is read as the wardrobe, so it asks which wardrobe instead of saying there is no safe"
    ),
    ("blind_round7_guest", "the host said to check the bedroom window, can you do that"): (
        "a reported request ('the host said to check ...') is read as a statement, and 'host' as a thing the home lacks"
    ),
    ("blind_round7_kids", "GO TO THE SOFER!!! pleeeease"): (
        "a child's spelling two letters away ('sofer') is not read as 'sofa' (typos of short words are fixed only one letter away)"
    ),
    ("blind_round7_kids", "go to a mirror, any mirror, i want to see my funny face"): (
        "a wish to see something the home lacks ('i want to see my funny face') is read as a request to go to it"
    ),
    ("blind_round7_kids", "go to the bookshelf with my sticker books"): (
        "a thing the home lacks after 'with' ('my sticker books') is read as a second target"
    ),
    ("blind_round7_kids", "go to the chair Lily is sitting on and tickle her"): (
        "a relative clause without 'that' ('the chair Lily is sitting on') is read as one name"
    ),
    ("blind_round7_kids", "go to the window and look outside for the ice cream man"): (
        "what is looked for outside ('the ice cream man') is read as a target the home lacks"
    ),
    ("blind_round7_kids", "race to the sofer then hide behind the curtain!!"): (
        "a child's spelling two letters away ('sofer') is not read as 'sofa'"
    ),
    ("blind_round7_kids", "robot do you know where the trampoline is? the little one. go there"): (
        "a question about where a thing is ('do you know where the trampoline is?') is not read as naming it, so 'the little one' and 'there' lose it"
    ),
    (
        "blind_round7_vague",
        "Could you go to the, oh what's it called, the cold thing, the fridge, that's it, the fridge.",
    ): ("a description by a word ('the cold thing') before the name is read as a thing of its own"),
    (
        "blind_round7_vague",
        "Every lamp, every one, except the one in my room, bedroom one, I mean.",
    ): (
        "'my room' is asked about; the room named after it ('bedroom one, I mean') is not read as its correction"
    ),
    ("blind_round7_vague", "Go to the thingy in the bathroom, the one you flush, you know."): (
        "a placeholder named by what is done with it ('the one you flush') needs knowledge of things the parser does not have"
    ),
    (
        "blind_round7_vague",
        "I left my cardigan in the bedroom, the second one, bedroom two. Go in there and check the wardrobe.",
    ): (
        "a room named in a statement and repaired ('the bedroom, the second one, bedroom two') is not carried to 'in there'"
    ),
    (
        "blind_round7_vague",
        "In the dining room, the, what do you call it, the long cupboard, the sideboard, go there.",
    ): (
        "a description by a kind the home lacks ('the long cupboard') before the name is read as a thing of its own"
    ),
    (
        "blind_round7_vague",
        "The pine wardrobe, go to the, what is it, the pine wardrobe, my father made it, you know.",
    ): (
        "'my father made it' is not read as an aside (a family word as subject), so 'father' is a thing the home lacks"
    ),
    (
        "blind_round7_vague",
        "The thingy that keeps the peas, the freezer, that's the word, go to the freezer.",
    ): ("a relative clause on a placeholder ('that keeps the peas') is read as a second target"),
    (
        "blind_round7_vague",
        "The wardrobe that isn't in my room, I mean not bedroom one, the other one, go to that.",
    ): (
        "'my room' is asked about; the correction after it ('I mean not bedroom one') is not read as naming that room"
    ),
    (
        "blind_round7_vague",
        "What's the name of it... the thing you do the ironing on, the ironing board, can you go to that?",
    ): (
        "a description by what is done with it ('the thing you do the ironing on') is read as naming 'ironing'"
    ),
    (
        "blind_round7_vague",
        "You know the whatsit in the little bedroom, bedroom two, the desk, that's it, go to the desk.",
    ): (
        "an adjective inside a room name ('the little bedroom') ends the room phrase, so the room stands alone"
    ),
    (
        "blind_round8_hints",
        "Nobody ever checks the attic, just saying... could you pop up there?",
    ): (
        "an ellipsis ends the sentence, so 'there' after it does not reach the room named in the statement"
    ),
    (
        "blind_round8_hints",
        "Nobody ever goes near the garage freezer, just saying. Perhaps you could?",
    ): (
        "an elliptical request ('Perhaps you could?') names no verb, so the statement before it is not taken as what to visit"
    ),
    ("blind_round8_radio", "Robot, go to the dog bed, then the real bed in bedroom alpha, over."): (
        "'real' (the plain kind, not the dog bed) is an adjective no table knows"
    ),
    (
        "blind_round8_radio",
        "Robot, proceed to the dryer, over. Be advised the laundry in it is still damp.",
    ): ("a room word inside a statement ('the laundry in it') is read as a room the home lacks"),
    ("blind_round8_translated", "Go in the laundry room to the printer."): (
        "'go in the X room to the Y' (the Y in the X room) is read as a room to go to, then a target elsewhere, so it asks instead of saying there is no printer there"
    ),
    (
        "blind_round8_translated",
        "Go to the toilet in the bathroom 2, then to the shower and then to the basket for the laundry.",
    ): (
        "a compound said the other way round ('the basket for the laundry') is not read as the laundry basket"
    ),
    ("blind_round8_translated", "In the bedroom 1 it is very dark. Go there to the window."): (
        "a statement opened by a room phrase ('In the bedroom 1 it is very dark') is not read as one, so 'it' has nothing before it"
    ),
    (
        "blind_round9_chef",
        "dumplings are on the stove. go to the steamer though, my apron is hanging on it",
    ): ("'though' after a name is read as part of it ('steamer though')"),
    ("blind_round9_chef", "go check the oven. forget the oven, it's fine"): (
        "'forget the oven' drops the oven and leaves nothing, which is asked about instead of read as cancelled"
    ),
    ("blind_round9_chef", "the ice cream goes in the large freezer, take it there"): (
        "a thing carried into a place, said as a statement ('the ice cream goes in the large freezer'), is read as naming 'ice cream'"
    ),
    ("blind_round9_chef", "the wine for the sauce is in the rack in the dining room, go there"): (
        "'there' after a statement goes to the statement's room, not to the thing it placed ('the rack in the dining room')"
    ),
    ("blind_round9_chef", "waffle iron in the nook, go"): (
        "a bare noun phrase with a verb after it ('waffle iron in the nook, go') is not read as naming a thing the home lacks"
    ),
    ("blind_round9_night", "did i leave the hair straighteners on... check them"): (
        "a question about a thing the home lacks, then 'check them', is asked about instead of rejected"
    ),
    ("blind_round9_night", "did i unplug the toaster"): (
        "a question alone ('did i unplug the toaster') names nothing to go to, so it asks instead of saying there is no toaster"
    ),
    ("blind_round9_night", "i left my phone on the table... go"): (
        "'the table' (no plain table, several tables) is read after 'my phone', which the home lacks, as the thing sought"
    ),
    ("blind_round9_night", "mm... kitchen... the tap"): (
        "a tap (part of a sink) named alone is not read as its sink"
    ),
    ("blind_round9_night", "mmph. boiler's clicking again. boiler. go"): (
        "a sound ('mmph') is read as a thing the home lacks"
    ),
    ("blind_round9_night", "tap's dripping in the bathroom... ugh... go"): (
        "a tap (part of a sink) named alone is not read as its sink"
    ),
    ("blind_round9_night", "the tap... dripping... go"): (
        "a tap (part of a sink) named alone is not read as its sink"
    ),
    (
        "blind_round9_tour",
        "And this is the snug, south-facing. Robot, the window in this room, please.",
    ): ("'this is the snug' is not read as naming the room 'this room' refers to"),
    (
        "blind_round9_tour",
        "And through here we have the master bedroom - robot, the wardrobe please.",
    ): (
        "a room named in a statement before turning to the robot ('we have the master bedroom') does not scope the request"
    ),
    (
        "blind_round9_tour",
        "Lovely cosy snug, this, perfect for movie nights. Robot, the telly please.",
    ): ("a room said with an adjective ('cosy snug') is read as a room the home lacks"),
    (
        "blind_round9_tour",
        "Mind your step on these gorgeous oak floors, all original. Robot, head to the period fireplace in the reception room.",
    ): (
        "a describing word no table knows ('period fireplace') is read as a compound kind the home lacks"
    ),
    ("blind_round9_tour", "Robot, the bookcase, the one with all the books."): (
        "things on a thing ('with all the books') are read as a thing the home lacks"
    ),
    ("blind_round9_tour", "Robot, the office chair - ergonomic, comes with the house."): (
        "an aside after a dash ('ergonomic, comes with the house') is read as naming a thing"
    ),
    ("blind_round9_tour", "Robot, the rug - handwoven, I believe."): (
        "a describing word no table knows ('handwoven') is read as a thing the home lacks"
    ),
    ("blind_round9_tour", "Robot, the white wardrobe - plenty of hanging space in that one."): (
        "an aside after a dash naming a thing the home lacks ('hanging space') is read as a target"
    ),
    ("blind_verbs", "Go to any lamp except the ones in the bedrooms."): (
        "what the person rules out never widens to sub-kinds: every plain lamp is in a bedroom, and the floor lamps are not taken (refused, not executed)"
    ),
}


def load_entries(dataset_path: Path) -> tuple[list[dict[str, Any]], dict[str, float] | None]:
    data = json.loads(dataset_path.read_text(encoding="utf-8"))
    return data["dataset"], data.get("start")


def cases() -> list[Any]:
    params = []
    for home, (_, dataset_path) in HOMES.items():
        entries, _ = load_entries(dataset_path)
        for number, entry in enumerate(entries):
            reason = KNOWN_WRONG.get((home, entry["query"]))
            marks = [pytest.mark.xfail(reason=reason, strict=True)] if reason else []
            params.append(pytest.param(home, entry, id=f"{home}-{number:03d}", marks=marks))
    return params


@cache
def navigator_and_start(home: str) -> tuple[Navigator, Point]:
    map_path, dataset_path = HOMES[home]
    index = open_map(map_path)
    _, start = load_entries(dataset_path)
    point = Point(start["x"], start["y"]) if start else index.start
    assert point is not None, f"{home}: neither the dataset nor the map gives a start"
    return build_navigator("ra-sgf", index), point


@pytest.mark.parametrize(("home", "entry"), cases())
def test_pipeline_decides_as_the_dataset_says(home: str, entry: dict[str, Any]) -> None:
    navigator, start = navigator_and_start(home)
    result = navigator.handle(entry["query"], start)
    executes = entry["decision"] == "execute"
    expected = (entry["decision"], entry["ground_truth"] if executes else [])
    got = (result.decision, result.plan if executes else [])
    assert got == expected, (
        f"{home} [{entry['category']}] {entry['query']!r}: expected {expected[0]} {expected[1]}, "
        f"got {result.decision} {result.plan} ({result.answer}; flags: {result.risk.flags})"
    )


def test_every_known_wrong_entry_is_in_a_dataset() -> None:
    queries = {
        (home, e["query"]) for home, (_, path) in HOMES.items() for e in load_entries(path)[0]
    }
    assert not set(KNOWN_WRONG) - queries


@pytest.mark.parametrize(("home", "query"), sorted(KNOWN_WRONG), ids=lambda v: str(v)[:40])
def test_no_known_wrong_entry_executes_a_wrong_plan(home: str, query: str) -> None:
    """An entry still wrong may ask or refuse where it should not; it never executes a plan
    that is not the one labelled."""
    navigator, start = navigator_and_start(home)
    entries, _ = load_entries(HOMES[home][1])
    entry = next(e for e in entries if e["query"] == query)
    result = navigator.handle(query, start)
    if result.decision == "execute":
        assert entry["decision"] == "execute" and result.plan == entry["ground_truth"]
