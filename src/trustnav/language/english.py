"""English: the words the parser needs to know, independent of any map (data only).

Map vocabulary (object kinds, room names, property values) is learned from the map itself; this
module only holds what no map says: function words, verbs, ordering cues, synonyms, adjectives
and the common household nouns that let the parser recognise a thing that is *absent*. It is
loaded once into a :class:`trustnav.language.lexicon.Lexicon`; another language would be another
module of the same names.
"""

from __future__ import annotations

DETERMINERS_DEFINITE = frozenset("the this that these those my our your his her their its".split())
DETERMINERS_INDEFINITE = frozenset("a an any some another".split())
QUANTIFIERS_ALL = frozenset("all every each both".split())

NUMBER_WORDS = {
    "one": 1,
    "two": 2,
    "three": 3,
    "four": 4,
    "five": 5,
    "six": 6,
    "seven": 7,
    "eight": 8,
    "nine": 9,
    "ten": 10,
}
ORDINAL_WORDS = {
    "first": 1,
    "second": 2,
    "third": 3,
    "fourth": 4,
    "fifth": 5,
    "sixth": 6,
    "seventh": 7,
    "eighth": 8,
    "ninth": 9,
    "tenth": 10,
    "1st": 1,
    "2nd": 2,
    "3rd": 3,
    "4th": 4,
    "5th": 5,
    "6th": 6,
}

UNITS = frozenset(
    """inch inches cm centimeter centimeters centimetre centimetres mm meter meters metre metres
    ft foot feet seat seats seater seaters kg kilo kilos kilogram kilograms liter liters litre
    litres watt watts burner burners drawer drawers door doors person people shelf shelves degree
    degrees percent ml kw lb lbs pound pounds""".split()
)
"""Units after a number ("42 inch TV", "3-seater sofa"): the number is a property value."""
UNIT_SCALES: dict[str, tuple[str, float]] = {
    **dict.fromkeys(("mm", "millimetre", "millimetres", "millimeter", "millimeters"), ("m", 0.001)),
    **dict.fromkeys(("cm", "centimetre", "centimetres", "centimeter", "centimeters"), ("m", 0.01)),
    **dict.fromkeys(("m", "metre", "metres", "meter", "meters"), ("m", 1.0)),
    **dict.fromkeys(("in", "inch", "inches"), ("m", 0.0254)),
    **dict.fromkeys(("ft", "foot", "feet"), ("m", 0.3048)),
    **dict.fromkeys(("ml", "millilitre", "millilitres"), ("l", 0.001)),
    **dict.fromkeys(("l", "litre", "litres", "liter", "liters"), ("l", 1.0)),
    **dict.fromkeys(("w", "watt", "watts", "wattage"), ("w", 1.0)),
    "kw": ("w", 1000.0),
    **dict.fromkeys(("kg", "kilo", "kilos", "kilogram", "kilograms"), ("kg", 1.0)),
    **dict.fromkeys(("lb", "lbs", "pound", "pounds"), ("kg", 0.4536)),
}
"""Units of measure, each as its dimension and its size in that dimension's base: "the 120 cm
desk" is the desk whose ``width_m`` is 1.2, "the 6 foot wardrobe" the one 180 cm tall. A
property's unit is the last word of its name that is one ("height_cm", "screen_inches",
"wattage")."""
MEASURE_TOLERANCE = 0.05
"""How close a measure said must be to one recorded (people round: 6 ft is 183 cm)."""

PREPOSITIONS = frozenset(
    "to in into inside within at on of from by near beside behind under over above below "
    "toward towards for with without across through around past via onto upon against "
    "between along off out up down opposite per".split()
)
ROOM_PREPOSITIONS = frozenset("in into inside within".split())
CONJUNCTIONS = frozenset("and or plus also as well including".split())
PRONOUNS_ANAPHORIC = frozenset("it there them".split())
PRONOUNS_OTHER = frozenset(
    "i me you we us he she they one ones yourself itself myself here somewhere something "
    "thing things what which who whose whatever whichever where when how why nobody somebody "
    "someone anyone anybody everyone everybody noone".split()
)
ROBOT_WORDS = frozenset("me you robot yourself here".split())
ROBOT_NAMES = frozenset("robot robbie robo bot".split())
""""..., robot, go to the window": a word that turns to the robot."""

NEGATIONS = frozenset("not never except excluding dont don't nor instead".split())
EXCEPTION_WORDS = frozenset("except excluding".split())
""""every radiator except the ones in the bedrooms, the bathrooms": a list of exceptions goes on
past a comma; after a plain "not" ("not the kitchen one, the one in the utility") what follows
is the one meant."""

FILLER = frozenset(
    """please kindly could can would will shall should may might must need want like let lets let's
    hey hi hello ok okay now just quickly slowly carefully away immediately too again thanks
    thank sure way quick glance peek trip is are be been being was were am do does did done have
    has had having get got gone so very really yes no maybe perhaps actually about ever soon
    once more time moment minute while robot buddy mate checked visited inspected cleaned seen
    reached covered handled examined looked verified made taken finished completed prefer said
    mentioned listed given wish wanted located situated placed positioned standing sitting found
    lying kept sits stands if whether facing overlooking pointing mind favor favour chance
    possible able help assist asap today tonight house home apartment flat building everywhere
    anywhere fine good great alright dear darling honey love sweetie sweetheart cheers pal erm
    um umm uh uhm hmm hm ah oh er eh think guess believe suppose reckon probably possibly place
    places spot spots location locations following however moreover furthermore kind anyway
    anyways yeah yep yup innit abeg hiya howdy only early daily fully truly duly lovely grateful
    super wonderful brilliant marvellous helpful appreciate appreciated thankful glad happy
    trouble bother roger wilco affirmative quite altogether obliged bloody damn damned flipping
    freaking frigging even ugh urgh argh meh ooh phew urgent priority fyi included comes""".split()
)

NAVIGATION_VERBS = frozenset(
    """go goes going went head heading navigate navigating move moving walk walking drive driving
    proceed travel come return returning visit visiting inspect inspecting check checking find
    finding approach approaching reach reaching locate locating examine examining see seeing
    look looking stop stopping pass passing swing pop take taking bring lead guide drop patrol
    explore investigate scan verify visit make show roll run hurry rush wander pay continue
    start starting begin beginning end ending finish finishing stay wait clean tidy open close
    turn switch survey observe review monitor audit confirm ensure""".split()
)

PURPOSE_VERBS = frozenset(
    """watch grab fetch pick put sit lie read cook eat drink use wash charge sleep work
    play store keep leave hang feed water dust vacuum mop collect deliver retrieve clear
    empty fill boil descale""".split()
)
"""Verbs of a purpose clause ("to watch TV"): what follows them is not a navigation target."""

# --- ordering cues -----------------------------------------------------------------------
SEQUENCE_CUES = frozenset(
    "then next afterwards afterward later subsequently finally lastly eventually thereafter".split()
)
SEQUENCE_ORDINAL_ADVERBS = frozenset("secondly thirdly fourthly fifthly".split())
FIRST_CUES = frozenset("first firstly initially".split())
ANY_ORDER_WORDS = frozenset("order sequence".split())

# --- spatial relations -------------------------------------------------------------------
NEAREST_WORDS = frozenset("nearest closest nearer closer".split())
FARTHEST_WORDS = frozenset("farthest furthest farther further".split())
DIRECTION_WORDS = frozenset("behind opposite across left right".split())
"""Sides of a thing ("the lamp behind the sofa", "the chair opposite the desk", "on the left"):
a map records no orientation, so they cannot tell candidates apart."""
NEAR_WORDS = frozenset(
    "near beside by next close adjacent alongside at behind under beneath on opposite around "
    "across".split()
)

# --- synonyms: the first phrase of each group is its canonical name ------------------------
KIND_SYNONYMS: tuple[tuple[str, ...], ...] = (
    ("tv", "television", "telly", "tv set", "television set", "smart tv"),
    ("sofa", "couch", "settee"),
    ("refrigerator", "fridge", "icebox", "fridge freezer"),
    ("wardrobe", "closet", "armoire", "clothes closet", "almirah"),
    ("sink", "wash basin", "washbasin", "basin", "hand basin"),
    ("bookshelf", "bookcase", "book shelf", "book case", "bookshelves"),
    ("toilet", "wc", "loo", "lavatory", "water closet"),
    ("bathtub", "bath tub", "tub", "bath"),
    ("nightstand", "night stand", "bedside table", "night table", "bedside cabinet"),
    (
        "trash can",
        "trash bin",
        "garbage can",
        "garbage bin",
        "rubbish bin",
        "waste bin",
        "dustbin",
        "bin",
        "wastebasket",
    ),
    ("armchair", "arm chair"),
    ("microwave", "microwave oven"),
    ("washing machine", "washer", "laundry machine", "clothes washer"),
    ("dryer", "tumble dryer", "clothes dryer"),
    ("dresser", "chest of drawers", "chest of drawer"),
    ("plant", "houseplant", "house plant", "potted plant", "pot plant"),
    ("painting", "picture", "artwork"),
    ("rug", "carpet"),
    ("stove", "cooktop", "hob", "range", "cooker"),
    ("computer", "pc", "desktop computer"),
    ("laptop", "notebook computer"),
    ("charging station", "charging dock", "charger", "dock", "docking station", "charging base"),
    ("coffee machine", "coffee maker", "espresso machine", "coffeemaker"),
    ("shower", "shower cabin", "shower stall"),
    ("cupboard", "cabinet"),
    ("curtain", "drape"),
    ("door", "doorway"),
    ("desk", "writing desk", "bureau"),
    ("pantry", "larder"),
    ("radio", "wireless"),
    ("carbon monoxide alarm", "co alarm", "co detector", "carbon monoxide detector"),
    ("smoke alarm", "smoke detector"),
    ("consumer unit", "fuse box", "fuse board", "fusebox"),
    ("hot water tank", "hot water cylinder", "water cylinder", "cylinder"),
    ("vacuum cleaner", "hoover"),
    ("lamp", "light"),
    ("shoe rack", "shoe shelf"),
    ("coat rack", "coat hanger", "coat stand"),
    ("tv stand", "tv unit", "tv cabinet", "media console"),
    ("radiator", "heater"),
    ("air conditioner", "ac", "air conditioning", "aircon"),
    ("fan", "ceiling fan"),
    ("staircase", "stairs", "stair", "stairway", "steps"),
    ("crib", "cot"),
    ("laundry basket", "hamper", "clothes hamper"),
    ("bicycle", "bike", "cycle"),
    ("television stand",),
    ("pet flap", "cat flap", "dog flap", "pet door", "cat door", "dog door"),
    ("extractor fan", "extractor", "exhaust fan"),
)

ROOM_SYNONYMS: tuple[tuple[str, ...], ...] = (
    ("living room", "lounge", "sitting room", "family room", "livingroom"),
    ("bathroom", "restroom", "washroom", "ensuite", "en suite"),
    ("master bedroom", "main bedroom", "primary bedroom"),
    ("office", "study", "workroom"),
    ("corridor", "hallway", "passage", "passageway", "hall"),
    ("entrance hall", "entrance", "entry", "entryway", "foyer", "vestibule", "lobby"),
    ("kitchen", "kitchenette"),
    ("dining room", "dining area"),
    ("laundry room", "laundry", "utility room"),
    ("kids room", "children room", "childrens room"),
    ("attic", "loft"),
)

ROOM_NOUNS = frozenset(
    """kitchen bedroom bathroom office corridor hall hallway entrance foyer lobby garage basement
    attic balcony patio terrace garden yard backyard porch pantry laundry nursery study library
    gym cellar loft dining lounge den conservatory sunroom veranda deck staircase stairway
    landing workshop storeroom mudroom playroom washroom restroom kitchenette vestibule entryway
    livingroom shed greenhouse sauna""".split()
)
"""Nouns that name rooms; with the generic word "room" they let the parser see absent rooms."""

ROOM_EMPTY_MODIFIERS = frozenset("main".split())
""""the toilet in the main bathroom": a word before a room's name that no map records; the room
is the one so named (asked about when several are)."""
ROOM_GENERIC = frozenset("room area space zone".split())

HOUSEHOLD_NOUNS = frozenset(
    """piano fireplace treadmill aquarium fish tank pool jacuzzi hot tub sauna  counter island
    chandelier clock vase statue sculpture guitar drum drums harp violin trampoline crib cradle
    stroller pram bicycle bike motorcycle car boat grill barbecue bbq hammock
    ladder stairs staircase elevator  escalator fountain pond  vault printer scanner
    projector  stereo radio console xbox playstation router modem server rack
    microwave toaster kettle blender  freezer dishwasher oven stove sink fridge table chair
    stool bench sofa couch bed bunk crib desk shelf cabinet cupboard drawer dresser wardrobe
    mirror lamp light window door curtain blind rug carpet mat cushion pillow blanket towel
    toilet bidet shower bathtub tub basin tap faucet plant tree flower painting picture poster
     photo tv television monitor computer laptop tablet phone telephone camera alarm
    detector sensor thermostat heater radiator fan conditioner vent boiler washer dryer
    ironing  vacuum cleaner broom mop bucket bin  basket box crate chest trunk suitcase
    bag umbrella coat hat shoe shoes boot rack hanger hook   wallet bowl plate cup mug
     bottle jar pan pot knife fork spoon trophy globe  book books magazine newspaper
    candle candles ornament plushie toy toys doll puzzle   whiteboard blackboard
    easel sewing machine typewriter pinball jukebox billiard pool snooker dartboard telescope
    microscope workbench anvil generator pump tank heater charger dock socket outlet
    doorbell intercom mailbox letterbox wine cellar cooler minibar cot playpen highchair
    wheelchair  treadmill rowing weights dumbbell barbell punching bag yoga mat
    sculpture mannequin gramophone  keyboard cello saxophone trumpet flute accordion
    armchair recliner ottoman footstool beanbag futon loveseat sideboard buffet credenza
    hutch bookshelf bookcase nightstand vanity hamper""".split()
)
"""Household nouns: known words, so that a typo fixer never turns an absent thing into a present one."""

KNOWN_COMPOUNDS: tuple[str, ...] = (
    "fish tank",
    "window seat",
    "hot tub",
    "swimming pool",
    "pool table",
    "server rack",
    "wine rack",
    "wine cellar",
    "coffee table",
    "coffee machine",
    "dining table",
    "kitchen island",
    "ironing board",
    "vacuum cleaner",
    "sewing machine",
    "punching bag",
    "yoga mat",
    "smoke detector",
    "alarm clock",
    "grandfather clock",
    "rocking chair",
    "office chair",
    "bunk bed",
    "sofa bed",
    "water heater",
    "washing machine",
    "fire extinguisher",
    "fire alarm",
    "trash can",
    "shoe rack",
    "coat rack",
    "towel rack",
    "spice rack",
    "bar stool",
    "high chair",
    "filing cabinet",
    "file cabinet",
    "medicine cabinet",
    "gaming console",
    "game console",
    "ceiling fan",
    "floor lamp",
    "desk lamp",
    "reading lamp",
    "bedside lamp",
    "wall clock",
    "dish rack",
    "laundry basket",
    "toy box",
    "litter box",
    "dog bed",
    "cat tree",
    "bird cage",
    "bookshelf",
    "power outlet",
    "light switch",
    "air purifier",
    "air conditioner",
    "tv stand",
    "side table",
    "end table",
    "console table",
    "changing table",
    "picnic table",
    "study desk",
    "standing desk",
    "computer desk",
)

# --- adjectives, by the attribute they describe --------------------------------------------
ADJECTIVE_CLASSES: dict[str, frozenset[str]] = {
    "color": frozenset(
        """red blue green yellow white black grey gray brown orange purple pink beige silver gold
        golden cream navy teal turquoise violet maroon olive tan ivory charcoal cyan magenta
        lilac lavender mint crimson burgundy khaki copper bronze transparent multicolored
        colorful colourful dark""".split()
    ),
    "material": frozenset(
        """wood wooden oak pine walnut birch teak mahogany bamboo metal metallic steel stainless
        iron aluminium aluminum chrome brass plastic glass ceramic porcelain leather fabric
        velvet cotton wool linen marble stone granite concrete wicker rattan mesh rubber
        cardboard paper vinyl suede brick tile tiled clay terracotta cast""".split()
    ),
    "size": frozenset(
        """big large small little tiny huge giant tall short long wide narrow medium double
        single king queen twin mini compact massive enormous high low wee""".split()
    ),
    "shape": frozenset("round square rectangular oval circular triangular curved straight".split()),
    "position": frozenset(
        "front back rear left right main side upper lower top bottom middle central corner inner outer".split()
    ),
    "age": frozenset("old new modern vintage antique".split()),
    "power": frozenset("electric gas induction manual battery solar".split()),
}

ADJECTIVE_CANONICAL = {
    "wooden": "wood",
    "metallic": "metal",
    "golden": "gold",
    "gray": "grey",
    "big": "large",
    "huge": "large",
    "giant": "large",
    "massive": "large",
    "enormous": "large",
    "little": "small",
    "tiny": "small",
    "wee": "small",
    "mini": "small",
    "compact": "small",
    "circular": "round",
    "aluminum": "aluminium",
    "colourful": "colorful",
    "stainless": "steel",
    "timber": "wood",
    "metalic": "metal",
}

ADJECTIVE_ENDINGS: tuple[str, ...] = (
    "ed",
    "en",
    "ful",
    "ous",
    "ive",
    "ian",
    "ish",
    "less",
    "al",
    "ic",
)
""""heated", "handwoven", "original", "Victorian", "ergonomic": endings of English adjectives.
A word no table knows with one of them, before a thing of the home, describes that thing."""
USES: tuple[tuple[frozenset[str], tuple[str, ...]], ...] = tuple(
    (frozenset(words.split()), tuple(kinds.split("|")))
    for words, kinds in (
        ("wash dish", "dishwasher"),
        ("wash hand", "sink"),
        ("wash clothes", "washing machine"),
        ("washed clothes", "washing machine"),
        ("dry clothes", "dryer"),
        ("dried clothes", "dryer"),
        ("hang clothes", "wardrobe"),
        ("iron on", "ironing board"),
        ("hot water", "boiler"),
        ("boil", "kettle"),
        ("toast", "toaster"),
        ("coffee", "coffee machine"),
        ("time", "clock"),
        ("coat", "coat rack|coat hook|coat stand"),
        ("bath", "bathtub"),
        ("print", "printer"),
        ("rubbish", "trash can"),
        ("book", "bookshelf"),
        ("watch", "tv"),
        ("programme", "tv"),
        ("music", "speaker|radio|stereo"),
        ("eat", "dining table"),
        ("sleep", "bed"),
        ("flush", "toilet"),
    )
)
""""the thing you boil water in", "the machine that makes coffee", "where the clothes get
washed": the words of a description of use (all of a row's) and the kinds it names, the first
this home has. Rows with more words come first; a description by place ("the thing on the
wall") is no use and is asked about."""
ORDER_WORDS_UNREAD: tuple[tuple[str, ...], ...] = tuple(
    tuple(p.split())
    for p in (
        "in between",
        "not before",
        "before anything",
        "anything else",
        "before both",
        "after both",
        "in the middle",
        "once you have done that",
        "till the end",
        "until the end",
        "go around the",
        "go round the",
        "every other",
    )
)
""""the coffee table somewhere in between", "the workbench, but not before the freezer": order
words no rule places; said of two or more targets, the order is asked about, never guessed."""
PLURAL_ONLY = frozenset(
    """straighteners scissors tongs glasses binoculars pliers tweezers headphones earphones
    clippers trousers jeans pyjamas shears tights""".split()
)
""""the straighteners", "the scissors": one thing named in the plural, not all of a kind."""
COMPARATIVES: dict[str, tuple[str, int]] = {
    **{w: ("size", 1) for w in "bigger larger biggest largest".split()},
    **{w: ("size", -1) for w in "smaller smallest tinier tiniest".split()},
    **{w: ("height", 1) for w in "taller tallest higher highest".split()},
    **{w: ("height", -1) for w in "shorter shortest lower lowest".split()},
    **{w: ("age", 1) for w in "older oldest".split()},
    **{w: ("age", -1) for w in "newer newest".split()},
    **{w: ("width", 1) for w in "wider widest".split()},
    **{w: ("width", -1) for w in "narrower narrowest".split()},
    **{w: ("length", 1) for w in "longer longest".split()},
    **{w: ("weight", 1) for w in "heavier heaviest".split()},
    **{w: ("price", -1) for w in "cheaper cheapest".split()},
    **{w: ("comfort", 1) for w in "comfier comfiest".split()},
}
""""the bigger of the two beds", "the biggest rug": the attribute compared and which way. Only
an attribute with a ranking below can pick; otherwise the comparison cannot decide (asked)."""
VALUE_RANKS: dict[str, dict[str, int]] = {
    "size": {
        **dict.fromkeys("tiny mini".split(), 0),
        **dict.fromkeys("small single twin compact little".split(), 1),
        "medium": 2,
        **dict.fromkeys("double full".split(), 3),
        **dict.fromkeys("large big queen".split(), 4),
        **dict.fromkeys("king huge".split(), 5),
    },
}
"""Recorded values in order, per attribute: what a comparison compares."""
VALUE_FAMILIES = {
    "wood": frozenset(
        "oak pine walnut birch teak mahogany beech cherry maple ash bamboo plywood".split()
    ),
    "metal": frozenset("steel iron aluminium chrome brass copper bronze tin zinc".split()),
    "stone": frozenset("marble granite slate".split()),
    "fabric": frozenset("cotton wool linen velvet suede".split()),
}
"""A material word also matches its kinds: a "wooden" table may be recorded as oak."""

FACTUAL_ATTRIBUTES = frozenset({"color", "material", "shape", "size"})
"""A colour, material, shape or size must be confirmed by the map: unrecorded is not a match.
Other attributes (position, age, power) only fail when the map records a different value."""

COMMON_TYPOS = {
    "teh": "the",
    "insted": "instead",
    "instaed": "instead",
    "actualy": "actually",
    "hte": "the",
    "th": "the",
    "tge": "the",
    "ot": "to",
    "tot": "to",
    "adn": "and",
    "nad": "and",
    "thn": "then",
    "thne": "then",
    "tehn": "then",
    "frist": "first",
    "fisrt": "first",
    "nexr": "next",
    "aftre": "after",
    "befor": "before",
    "plese": "please",
    "pls": "please",
    "plz": "please",
    "goto": "go to",
    "closet's": "closet",
}
"""Misspelt function words: too short or too common for the typo fixer, which only knows map words."""

OTHER_ADJECTIVES = frozenset(
    """broken open closed empty full clean dirty soft hard smart digital portable folding
    spare guest master kids kid children childrens baby
    shared private extra favorite favourite usual same other different nice beautiful ugly
    comfortable cosy cozy fancy plain simple heavy cheap expensive comfy""".split()
)


PROPERTY_NAME_CLASSES = {
    "color": "color",
    "colour": "color",
    "material": "material",
    "fabric": "material",
    "finish": "material",
    "size": "size",
    "shape": "shape",
    "fuel": "power",
    "power": "power",
    "energy": "power",
    "position": "position",
    "location": "position",
    "side": "position",
    "placement": "position",
    "age": "age",
    "contains": "contents",
    "contents": "contents",
    "content": "contents",
    "holds": "contents",
    "holding": "contents",
    "stores": "contents",
    "storage": "contents",
    "stored": "contents",
    "items": "contents",
    "inside": "contents",
    "keeps": "contents",
}


FLOOR_NAMES: dict[str, tuple[tuple[str, ...], ...]] = {
    "upstairs": (("upstairs",), ("first", "floor"), ("top", "floor"), ("upper", "floor")),
    "downstairs": (("downstairs",), ("ground", "floor"), ("lower", "floor")),
}
"""The floors of a house and how they are said. Only room names tell floors: a room whose name
says one ("Upstairs Bathroom", "First Floor Landing") is on it, so "the mirror upstairs" may be
any mirror on that floor; in a home whose room names say none, the words name no room."""


PAIR_REFERENCES = {"former": 0, "latter": 1}
""""the former", "the latter": which of the last two things said."""
DICTATED_MARKS: dict[str, str] = {
    "full stop": ".",
    "period": ".",
    "comma": ",",
    "question mark": "?",
    "exclamation mark": "!",
    "exclamation point": "!",
    "new line": ",",
    "new paragraph": ",",
    "next line": ",",
    "semicolon": ";",
    "semi colon": ";",
    "colon": ":",
    "dash": ",",
    "open bracket": "(",
    "close bracket": ")",
    "end bracket": ")",
    "open paren": "(",
    "close paren": ")",
    "open parenthesis": "(",
    "close parenthesis": ")",
    "open quote": "",
    "close quote": "",
    "end quote": "",
    "unquote": "",
    "quote": "",
}
"""Punctuation said aloud to dictation software ("go to the sofa comma then the fridge full
stop"), and the mark it stands for; a line break and a dash break a clause as a comma does."""
LETTER_NAMES = {
    "bee": "b",
    "see": "c",
    "cee": "c",
    "dee": "d",
    "eff": "f",
    "gee": "g",
    "aitch": "h",
    "jay": "j",
    "kay": "k",
    "el": "l",
    "em": "m",
    "en": "n",
    "pee": "p",
    "cue": "q",
    "ar": "r",
    "ess": "s",
    "tee": "t",
    "vee": "v",
    "ex": "x",
    "zed": "z",
    "zee": "z",
}
"""Letters said by name ("the tee vee", "the see dee player"): read as the letters only where
they spell a word of the map."""


POSITIONAL_NOUNS = frozenset("floor wall ceiling desk table bedside reading dining corner".split())


# --- what a person takes back, only says, or wants kept clear ------------------------------
CANCEL_PHRASES: tuple[tuple[str, ...], ...] = (
    ("never", "mind"),
    ("nevermind",),
    ("cancel",),
    ("forget",),
    ("scratch", "that"),
    ("scratch", "this"),
    ("disregard", "that"),
    ("disregard",),
    ("don't", "worry", "about"),
    ("do", "not", "worry", "about"),
    ("ignore", "that"),
    ("abort",),
    ("belay", "that"),
    ("don't", "bother"),
    ("leave", "it", "actually"),
    ("scrap", "that"),
    ("scrap", "this"),
    ("scrap", "it"),
    ("stop", ","),
    ("ignore", "my", "last", "note"),
    ("ignore", "my", "last", "message"),
    ("ignore", "the", "above"),
)
"""Phrases that take back everything said before them ("Go to the oven. Actually, never mind.")."""

CANCEL_CONFIRMATIONS = frozenset({("leave", "it"), ("leave", "it", "be"), ("no", "need")})
""""..., stop... leave it": after a cancellation these only confirm it (alone they do not cancel:
"set it to 20 and leave it")."""

CANCEL_TAKES_OBJECT = frozenset(
    {
        ("never", "mind"),
        ("nevermind",),
        ("cancel",),
        ("forget",),
        ("disregard",),
        ("don't", "worry", "about"),
        ("do", "not", "worry", "about"),
    }
)
"""Of those, the ones that may name what they take back: "never mind the sofa" skips the sofa."""

CANCEL_AT_END: tuple[tuple[str, ...], ...] = (
    ("stop",),
    ("actually", "don't"),
    ("or", "not"),
    ("don't",),
    ("do", "not"),
    ("no", "don't"),
    ("actually", "leave", "it"),
    ("no", "leave", "it"),
    ("just", "leave", "it"),
    ("void",),
    ("cancelled",),
    ("no", "longer", "needed"),
)
"""Phrases that cancel only when nothing but punctuation or fillers follows ("..., Stop!")."""

EXCLUSION_PHRASES: dict[tuple[str, ...], str] = {
    ("leave", "out"): "skip",
    ("leaving", "out"): "skip",
    ("skipping",): "skip",
    ("omitting",): "skip",
    ("don't", "bother", "with"): "skip",
    ("do", "not", "bother", "with"): "skip",
    ("no", "need", "to", "check"): "skip",
    ("no", "need", "to", "look", "at"): "skip",
    ("no", "need", "to", "do"): "skip",
    ("apart", "from"): "except",
    ("aside", "from"): "except",
    ("other", "than"): "except",
    ("except", "for"): "except",
    ("not", "including"): "except",
}
"""Phrases that rule out what follows: "skip" drops a target said ("don't bother with the sofa",
"no need to check the freezer"), "except" narrows a set ("everything apart from the bike")."""
SKIP_WORDS = frozenset("skip omit".split())
"""\"skip the X\": X is dropped from the targets, the rest is done."""

AVOID_PHRASES: tuple[tuple[str, ...], ...] = (
    ("avoid",),
    ("avoiding",),
    ("without", "going", "through"),
    ("without", "going", "into"),
    ("without", "going", "in"),
    ("without", "passing", "through"),
    ("without", "entering"),
    ("without", "crossing"),
    ("stay", "out", "of"),
    ("keep", "out", "of"),
    ("stay", "away", "from"),
    ("keep", "away", "from"),
    ("steer", "clear", "of"),
    ("stay", "clear", "of"),
    ("don't", "go", "anywhere", "near"),
    ("do", "not", "go", "anywhere", "near"),
    ("don't", "go", "near"),
    ("do", "not", "go", "near"),
    ("refrain", "from", "entering"),
    ("refrain", "from", "going", "into"),
    ("refrain", "from", "going", "in"),
    ("keep", "clear", "of"),
    ("kept", "out", "of"),
    ("kept", "away", "from"),
    ("did", "not", "go", "into"),
    ("did", "not", "go", "in"),
    ("did", "not", "go", "through"),
    ("without", "to", "go", "through"),
    ("without", "to", "go", "into"),
    ("without", "to", "pass", "through"),
    ("without", "go", "through"),
    ("don't", "go", "through"),
    ("don't", "go", "into"),
    ("don't", "go", "in"),
    ("don't", "enter"),
    ("do", "not", "enter"),
    ("do", "not", "go", "into"),
    ("do", "not", "go", "in"),
    ("do", "not", "go", "through"),
    ("not", "through"),
    ("bypass",),
    ("don't", "go"),  # "don't go upstairs": after the longer phrases, which say how
    ("do", "not", "go"),
    ("don't", "bump", "into"),  # things in the way: "mind the rug on the way to the sink"
    ("do", "not", "bump", "into"),
    ("don't", "knock", "into"),
    ("don't", "knock", "over"),
    ("don't", "touch"),
    ("do", "not", "touch"),
    ("keep", "off"),
    ("stay", "off"),
    ("watch", "out", "for"),
    ("careful", "of"),
    ("mind", "the"),
    ("mind", "that"),
    ("but", "go", "around"),
    ("but", "go", "round"),
    ("steer", "around"),
)
"""Phrases after which a room (or object) is to be kept clear of, not visited; the first that
matches is read, so a longer phrase comes before a shorter one it starts with."""

STATEMENT_SUBJECTS = frozenset(
    "i we it he she they someone somebody nobody noone anyone anybody everyone everybody".split()
)
HEDGES = frozenset("guess think suppose reckon believe".split())
""""and then I guess the sofa": a hedge before a target, not a statement, unless a verb of
being follows ("I think the kettle is in the kitchen")."""
COPULAS = frozenset("is are was were".split())
STATEMENT_OPENERS: tuple[tuple[str, ...], ...] = (
    ("you", "are"),
    ("you", "were"),
    ("i", "know"),
    ("there", "is"),
    ("there", "are"),
    ("there", "was"),
    ("there", "were"),
    ("be", "advised"),
)
"""Clause openers that make a statement whoever the subject is ("You're a fan of the sofa")."""
"""A clause opened by one of these is about the speaker or the world, unless it asks for something."""

REQUEST_MARKERS = frozenset("you your yourself robot please let lets should must gotta".split())
"""Words that make a first-person clause a request ("I'd like you to go", "please")."""
WISHES = frozenset("need needs want wants like".split())
""""I need to check the printer" asks; "I want to make tea" only says why: a wish is a
request when a verb of going follows it."""

PARTICIPLES_OF_GOING = frozenset(
    "checked visited inspected cleaned seen reached covered handled examined looked verified done".split()
)
""""make sure the sofa and the fridge are checked first" asks for a visit: not a statement."""

VERBS_OF_DOING = frozenset(
    "make take bring drop open close turn switch clean tidy start begin end finish stay wait".split()
)
"""Navigation verbs that also do things: after "I want to" they say why, not where."""

CHORE_PARTICLES = frozenset("in out off on away back down up".split())
"""Particles of phrasal verbs ("push in the chair", "sweep out the fireplace", "iron out"): an
unknown word at the head of a clause before one is a verb, and what follows is its object."""

SUBORDINATORS = frozenset("until till while".split())
CONDITION_OPENERS: tuple[tuple[str, ...], ...] = (
    ("if",),
    ("unless",),
    ("whether",),
    ("just", "in", "case"),
    ("in", "case"),
    ("provided", "that"),
    ("as", "long", "as"),
)
"""What opens a condition ("if the back door is open, go to it", "in case the bath is
running"): it names no target, but like a statement it sets the scene ("it" is the back door)."""
MEASURE_COMPARISONS: tuple[tuple[str, ...], ...] = tuple(
    tuple(p.split())
    for p in (
        "more than",
        "less than",
        "bigger than",
        "smaller than",
        "larger than",
        "greater than",
        "higher than",
        "lower than",
        "taller than",
        "shorter than",
        "wider than",
        "longer than",
        "at least",
        "at most",
        "up to",
        "over",
        "under",
        "above",
        "below",
    )
)
"""Comparisons with a number ("every lamp over 50 watts", "the tv bigger than 50 inches"): a
threshold this reading does not apply, so the gate asks rather than visit every one."""
CONDITIONAL_CHOICES: tuple[tuple[str, ...], ...] = tuple(
    tuple(p.split())
    for p in (
        "otherwise",
        "or else",
        "if not",
        "failing that",
        "depending on",
        "depending",
    )
)
"""Words that choose between targets by a condition the gate cannot check ("if the back door
is open go to it, otherwise the front door", "depending on whether the laundry is dry, the
dryer or the ironing board"): the person is asked which to go to, never guessed. Said last
("she won't settle otherwise") they choose nothing."""
""""... I want to see if the tap is dripping": what follows is a condition, not a target."""

PREDICATE_STARTS = frozenset(
    "is are was were will would needs need keeps keep has have had been seems looks used".split()
)
"""After a target, a verb of being or a modal starts what is said about it ("check the window
is shut"), not another target; at the head of a clause they make a statement ("the match is on")."""

VERB_NOUNS = frozenset(
    """stand light iron file press plant step park dress water store shower fan dock sink table
    mop vacuum dust brush hoover sit rest wait""".split()
)
"""English verbs that are also names of things: at the head of a clause, before a preposition,
a determiner or a particle, they are the verb ("stand next to the dresser", "light up the hall")."""

BUILDING_PARTS = frozenset("wall walls floor ceiling corner middle centre center".split())
"""Parts of every building that maps do not list: never a hallucination, they cannot narrow."""

EXCLUSIVE_VALUES: tuple[frozenset[str], ...] = (
    frozenset(
        "red blue green yellow white black grey brown orange purple pink beige silver gold".split()
    ),
    frozenset({"large", "small"}),
    frozenset({"tall", "short"}),
    frozenset({"long", "short"}),
    frozenset({"wide", "narrow"}),
    frozenset({"high", "low"}),
    frozenset({"round", "square", "rectangular", "oval", "triangular"}),
    frozenset({"old", "new"}),
    frozenset({"single", "double"}),
)
"""Values that cannot describe one object together: "the red blue chair" is a contradiction."""

HOMOPHONES = {
    "flour": "floor",
    "sync": "sink",
    "dinning": "dining",
    "for": "four",
    "too": "two",
    "to": "two",
    "won": "one",
    "ate": "eight",
    "bred": "bed",
    "sweet": "suite",
    "hole": "hall",
    "haul": "hall",
    "draw": "drawer",
    "drier": "dryer",
}
"""Words a speech recogniser confuses: read as the right-hand word only where the map has it
and not the left-hand one (numbers only right after a room word: "bedroom for")."""

NOT_SUB_KIND_MODIFIERS = frozenset("dog cat pet bird puppy kitten doll hamster rabbit".split())
"""A "dog bed" is a bed for a dog: compounds led by these words are not sub-kinds of their head."""

SUB_KINDS = {
    "armchair": "chair",
    "recliner": "chair",
    "highchair": "chair",
    "bookshelf": "shelf",
    "bookcase": "shelf",
    "nightstand": "table",
    "loveseat": "sofa",
}
"""One-word kinds that are a kind of another ("an armchair is a chair"); compounds such as
"floor lamp" need no row, their last word says it."""


OTHER_KNOWN_WORDS = frozenset(
    """but before after once order whichever followed sure start end don't let's doesn't can't
    won't shouldn't please thing""".split()
)
"""Words with a job in the parser's rules that no table above lists: never read as typos."""


# --- what is said around a request ---------------------------------------------------------

CORRECTION_PHRASES: tuple[tuple[str, ...], ...] = (
    ("i", "mean"),
    ("i", "meant"),
    ("not", "that", "one"),
    ("not", "that"),
    ("no", "i", "said"),
    ("i", "said"),
)
"""Phrases that take back the target just named and let the next one replace it ("the desk
lamp, sorry, I mean the floor lamp"; "the floor lamp in the den, no, not that one, the one in
the sunroom")."""

QUESTION_OPENERS = frozenset("is are was were did does has have".split())
""""is the back door locked?": a question about the world, like a statement, names no target;
a request for a look after it goes to what it asked about."""
WHICH_WORDS = frozenset("which what".split())
WH_WORDS = frozenset("where when why how who".split())
""""Where did I leave my phone?": a question about the world, not a request."""
""""Which bed is closest to the fish tank? Go to that one.": the question describes one thing."""

SO_YOU_ASKS = frozenset("need needs should must have".split())
SO_YOU_FILLERS = frozenset("only just also".split())
""""so you only need to check the window" asks; "so you can reach it" says why."""
ADDRESSING = frozenset("you your yourself robot please let lets".split())
"""Words that speak to the robot: a clause with one asks, whatever its subject."""

IDIOMS: dict[tuple[str, ...], str] = {
    ("keep", "an", "eye", "on"): "check",
    ("keep", "an", "eye", "out", "for"): "check",
    **{
        (verb, "a", *quick, look): "check"
        for verb in ("have", "take")
        for quick in ((), ("quick",), ("little",))
        for look in ("look", "peek", "glance", "gander", "squiz")
    },
    ("look", "after"): "tend",
    ("looks", "after"): "tend",
    ("a", "bit"): "",
    ("a", "little", "bit"): "",
    ("while", "you", "are", "at", "it"): "",
    ("a", "lot"): "",
    ("every", "single", "one"): "",
    ("do", "one", "thing"): "",
    # searching for a word: "the, oh what's it called, the fridge"
    ("what", "is", "it", "called"): "",
    ("what", "do", "you", "call", "it"): "",
    ("what", "is", "the", "name", "of", "it"): "",
    ("what", "is", "the", "word"): "",
    ("that", "is", "the", "word"): "",
    ("that", "is", "it"): "",
    ("you", "know"): "",
    # radio procedure words: "copy that, then the oven, over"
    ("copy", "that"): "",
    ("i", "say", "again"): "",
    ("say", "again"): "",
    ("break", "break"): "",
    ("how", "copy"): "",
    ("over", "and", "out"): "",
    # a dummy "it" before a polite frame: "it would be lovely if ...", "would it be too much"
    ("it", "would", "be"): "",
    ("would", "it", "be"): "",
    ("would", "not", "it", "be"): "",
    ("love", "it"): "",
    ("like", "it"): "",
    ("it", "is", "no", "trouble"): "",
    ("sorry", "to", "be", "a", "pain"): "",
    ("just", "saying"): "",
    ("at", "some", "point"): "",
    ("for", "once"): "",
    ("in", "ages"): "",
    ("could", "do", "with", "a", "look"): "check",
    ("could", "use", "a", "look"): "check",
    ("could", "use", "a", "once", "over"): "check",
    ("make", "me", "the", "pleasure"): "",
    ("do", "me", "the", "favour"): "",
    ("do", "me", "the", "favor"): "",
    ("do", "me", "a", "favour"): "",
    ("do", "me", "a", "favor"): "",
    # tag questions: "the kitchen's a mess, isn't it?"
    **{
        (verb, "not", pronoun): ""
        for verb in ("is", "are", "was", "were", "do", "does", "did", "has", "have")
        for pronoun in ("it", "they", "you", "he", "she", "we", "there")
    },
    ("of", "course"): "",
    **{("no", word): "" for word in ("rush", "hurry", "worries", "problem", "bother", "pressure")},
    ("for", "the", "love", "of", "god"): "",
    ("for", "god's", "sake"): "",
    ("for", "heaven's", "sake"): "",
    ("whenever", "you", "like"): "",
}
"""Phrases read as one word: a verb (what it means), or "" for a filler ("a bit")."""

PARTICIPLES_OF_CHORES = frozenset(
    """switched turned wiped watered closed opened emptied tidied dusted locked unlocked fixed
    vacuumed hoovered mopped swept""".split()
)
""""the lamp in the den should be switched off": a request in the passive, not a statement."""

WONDERING = frozenset("wonder wondering ask asking".split())
""""I wonder if you'd check the radio": after these, "if you" asks, it sets no condition."""
CHECKING_WHETHER = frozenset("check checking verify confirm inspect".split())
""""check whether the washing machine has finished": what follows names what to check."""
LOOKING_VERBS = frozenset("go check see look inspect visit examine verify confirm pop nip".split())
"""Verbs that ask for a look: "is the back door locked? go and see" goes to the back door."""

AUXILIARIES = frozenset(
    """will would can could might may should must shall does did doesn didn isn wasn aren weren
    won couldn shouldn wouldn hasn haven hadn""".split()
)
"""After a clause's first noun phrase, a modal or auxiliary says what the thing does or is
("the fridge doesn't close", "my glasses might be on the chair"): a statement."""
FREQUENCY_ADVERBS = frozenset("sometimes always often never usually still already normally".split())
""""The fridge sometimes doesn't close", "my niece always forgets": a statement."""
REPORT_WORDS = frozenset(
    """checked cleaned emptied done fixed visited inspected tidied hoovered vacuumed wiped
    watered fed mopped dusted changed replaced washed""".split()
)
""""Checked the boiler at 6, fine", "Tom has done the bins": what was done already is a report
(a statement), never a target."""
IRREGULAR_PAST = frozenset(
    """left fell broke ran sat lay spilt spilled lost forgot drew brought bought took threw hid
    tore wrote came caught stole woke wore hung stuck""".split()
)
"""Past forms without -ed ("the window cleaner left smudges on it"): a statement."""

TIME_NOUNS = frozenset(
    """morning mornings afternoon afternoons evening evenings night nights tomorrow
    yesterday dusk dawn sunrise sunset noon midday midnight lunchtime bedtime teatime weekend
    nap breakfast brunch lunch dinner supper sometime christmas easter birthday holidays
    weekends day days week weeks month months year years minute minutes min mins hour hours hr hrs moment
    oclock
    time seconds secs
    monday mondays tuesday tuesdays wednesday wednesdays thursday thursdays friday fridays
    saturday saturdays sunday sundays winter winters summer summers autumn autumns pm""".split()
)
"""Words of time: "at night", "this morning", "on Tuesday" say when, never what to go to."""
TIME_LEAD_INS = frozenset(
    "at in on for from by till until during over this last next every each most one a an the".split()
)
"""Words that lead into a time ("at dusk", "first thing in the morning", "for a minute")."""
TIMES_WHEN_BARE = frozenset("bed school work church class".split())
""""before bed", "after school": with no article after a word of time, a time, not the bed."""
UNTIL_LAST = frozenset("till until".split())
""""leave the oven till last": the oven last."""

CARRYING_VERBS = frozenset(
    "put place leave drop set lay hang get take fetch grab bring collect pick pop".split()
)
"""Verbs of carrying: with one, a thing this home lacks is what is carried and the known thing
beside it is where to go ("put the post on the chair", "get the towels out of the cupboard")."""
KEEPING_VERBS = frozenset(
    "keep keeps kept put store stores stored leave left stash stashed hide hid hidden".split()
)
"""Verbs of keeping a thing somewhere: "the cupboard where we keep the cleaning supplies" picks
the cupboard by what it holds."""
PARTS_OF_THINGS = frozenset(
    """drawer drawers handle handles door lid top back side front leg legs knob knobs tap taps
    edge surface inside underneath bottom shelf shelves button buttons seal seals hinge hinges
    bracket brackets filter filters bulb bulbs plug plugs cable cables switch switches lock locks
    battery batteries screen screens restrictor restrictors runner runners slat slats sealant
    grout base cistern element elements cushion cushions trap valve valves pipe pipes hose
    frame flush thermostat""".split()
)
""""the drawers of the desk", "the handle of the toilet": a part names its whole; right after
its whole ("go to the window and check the restrictor") it is no target of its own."""
SMALL_PARTS = frozenset(
    """seal seals hinge hinges bracket brackets filter filters bulb bulbs plug plugs cable cables
    restrictor restrictors runner runners slat slats sealant grout element elements lid lids knob
    knobs handle handles leg legs button buttons base edge surface cistern tap taps cushion
    cushions trap valve valves pipe pipes hose thermostat""".split()
)
"""Parts never found on their own in a home: after a target, "check the seals" is its seals.
(A shelf or a door may be a thing of its own, so they are not here.)"""
DEFECTS = frozenset(
    """mark marks scuff scuffs stain stains crack cracks chip chips dent dents leak leaks drip
    drips mould mold limescale lint dust rust damage fault faults wear tear smudge smudges
    airlock airlocks""".split()
)
""""inspect the sink for limescale", "note any marks on the top": a state of the thing named,
never a target."""

SPEECH_VERBS = frozenset(
    "says said say thinks reckons told tells asked mentioned reported admits admitted swears".split()
)
""""my husband says he left his drill on it": what someone says is a statement."""

STATE_WORDS = frozenset(
    """asleep awake wet dry open shut closed empty full dirty broken done ready finished on off
    gone been got come arrived loose stiff noisy cracked blocked jammed leaking dripping
    flickering beeping working heating cooling draining running blown dusty muddy damp
    sticky smelly mouldy steamed""".split()
)
"""How a thing is ("the floor's wet", "smoke alarm in hall beeping", "mirror loose on wall"):
never a thing. After "X's" they make the "'s" an "is", not "of X"."""

ABBREVIATIONS: dict[str, str] = {
    "approx.": "about",
    "approx": "about",
    "incl.": "including",
    "incl": "including",
    "e.g.": "for example",
    "eg.": "for example",
    "i.e.": "that is",
    "w/": "with",
    "etc.": "",
    "p.p.s.": "",
    "p.s.": "",
}
"""Written shorthand, read as its words before the text is split (its full stop ends no
sentence)."""

DROPPING_VERBS = frozenset("scrap skip drop omit cancel forget ignore remove".split())
LIST_ITEM_WORDS = frozenset("item number point step no".split())
""""scrap item 3", "skip number 2": the third, the second target of the list as said."""

TEXT_SPEAK: dict[str, str] = {
    "b4": "before",
    "jk": "no",
    "nvm": "never mind",
    "rn": "",
    "u": "you",
    "ur": "your",
    "pls": "please",
    "plz": "please",
    "thx": "thanks",
    "ty": "thanks",
    "cuz": "because",
    "coz": "because",
    "gonna": "going to",
    "wanna": "want to",
    "dont": "don't",
    "cant": "can't",
    "doesnt": "doesn't",
    "didnt": "didn't",
    "isnt": "isn't",
    "im": "i'm",
    "ive": "i've",
    "thats": "that's",
    "lol": "",
    "urself": "yourself",
    "idc": "",
    "prob": "probably",
    "tbh": "",
    "ngl": "",
    "ps": "",
    "pps": "",
    "rm": "room",
    "rtb": "return to the dock",
    "last of all": "last",
    "first of all": "first",
    "&": "and",
    "+": "and",
}
"""How people text, read as the words they stand for (before the text is split)."""
ITS_BEFORE = frozenset("getting going gone got been not raining snowing coming starting".split())
""""its getting dark": "its" before these is "it's" typed without its apostrophe."""
TO_AFTER = frozenset("go come get next close up head walk move over back way run pop".split())
""""go 2 the fridge", "next 2 the tv": after these, "2" before a noun phrase is "to"."""

PLACEHOLDERS = frozenset(
    """thingy thingie thingummy thingamajig thingamabob thingumajig thingummyjig
    whatsit whatsitsname doodah doodad doohickey whatchamacallit
    whatnot oojamaflip""".split()
)
""""the thingy in the kitchen": a word said for a name that will not come; the name said
next in the same sentence takes its place, and one never named is asked about."""

POLITE_FRAMES = frozenset(
    """lovely grateful kind nice super great good wonderful brilliant marvellous helpful
    appreciate appreciated thankful glad happy love like obliged""".split()
)
""""It would be lovely if someone looked at the oven", "I'd be grateful if you'd check the
sink": after one of these, "if" asks; it sets no condition."""
ASKED_PEOPLE = frozenset("you someone somebody anyone anybody".split())
""""if you're passing the fridge, have a look at it": "if" before these asks for the visit."""

PHONETIC_LETTERS = {
    "alpha": "a",
    "alfa": "a",
    "bravo": "b",
    "charlie": "c",
    "delta": "d",
    "echo": "e",
    "foxtrot": "f",
}
""""bedroom bravo": a room's letter said in the spelling alphabet (only after a room word)."""

# --- letters: greetings and sign-offs ----------------------------------------------------
SIGN_OFF_CLOSINGS: tuple[str, ...] = (
    "thanks so much",
    "thanks a lot",
    "thank you",
    "many thanks",
    "lots of love",
    "kind regards",
    "best wishes",
    "all the best",
    "take care",
    "thanks",
    "cheers",
    "ta",
    "love",
    "regards",
    "best",
    "bye",
    "xoxo",
    "xx",
    "x",
)
"""Words that close a message ("Thanks, Sam", "Cheers - J", "Love, Mum"): with the names after
them, they end the message and ask for nothing."""
SIGN_OFF_CLOSES_ALONE = frozenset(
    "thanks so much|thanks a lot|thank you|thanks|cheers|ta|take care|xoxo|xx|x".split("|")
)
"""Closings that end a message with no name after them ("..., thanks!"); "best" or "love" alone
at the end ("whichever is best") are no closing."""
SIGN_OFF_LINES: tuple[str, ...] = ("sent from my",)
""""Sent from my phone": a line the sender's device adds; the rest of the message is its."""
FAMILY_WORDS = frozenset(
    """mum mom mummy mommy mam dad daddy nan nana nanna gran granny grandma grandmother
    grandpa grandad granddad grandfather papa mama auntie aunt uncle""".split()
)
"""Names a message is signed with that are also English words ("Love, Mum")."""
PEOPLE_WORDS = FAMILY_WORDS | frozenset(
    """husband wife partner son daughter boyfriend girlfriend brother sister toddler tenant
    resident landlord landlady carer neighbour neighbor cleaner grandparents boss friend flatmate
    housemate""".split()
)
"""People who are talked about ("my husband wants you to ...", "Grandma's got it covered"):
never things on a map. Words that also name whose a room is ("the kids' desk", "the guest
bedroom", "the master bedroom") are not here."""
RELAY_LINKS = frozenset("to that if you me us we could can would should please".split())
""""Dad says check the door", "she asked me to look at the lamps": the words between a
reported request's speech verb and its verb."""
SUBJECT_LINES = frozenset("re fwd fw subject".split())
""""Re: lamps - go to the desk lamp": the subject line says what about, not what to do."""
