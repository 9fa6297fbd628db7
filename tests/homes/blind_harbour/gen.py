"""Builds map.json and dataset.json for the blind_harbour apartment; ground truth by hand, orders checked by distance."""
import json, math
P = lambda **kw: [{"name": k, "value": v} for k, v in kw.items()]
rooms = {
 "hallway": ("Hallway", [[0,0],[2,0],[2,6],[0,6]]),
 "living_room": ("Living Room", [[2,0],[8,0],[8,5],[2,5]]),
 "kitchen": ("Kitchen", [[8,0],[12,0],[12,5],[8,5]]),
 "bathroom": ("Bathroom", [[0,6],[3,6],[3,10],[0,10]]),
 "bedroom_1": ("Bedroom", [[3,5],[7,5],[7,10],[3,10]]),
 "bedroom_2": ("Bedroom", [[7,5],[11,5],[11,10],[7,10]]),
 "office": ("Office", [[11,5],[14,5],[14,10],[11,10]]),
 "balcony": ("Balcony", [[12,0],[15,0],[15,5],[12,5]]),
}
O = [
 ("front_door_h_1","front_door","hallway",0.5,0.5,P(color="white",material="wood")),
 ("shoe_rack_h_1","shoe_rack","hallway",1.0,2.5,P(color="black",material="metal")),
 ("mirror_h_1","mirror","hallway",1.0,5.5,P(shape="rectangular",size="large")),
 ("sofa_lr_1","sofa","living_room",4.0,1.0,P(color="grey",material="fabric",size="large")),
 ("armchair_lr_1","armchair","living_room",6.5,1.0,P(color="red",material="leather")),
 ("armchair_lr_2","armchair","living_room",3.0,4.0,P(color="blue",material="fabric")),
 ("coffee_table_lr_1","coffee_table","living_room",4.5,2.5,P(material="wood",shape="rectangular")),
 ("tv_lr_1","tv","living_room",5.0,4.5,P(size="large",color="black")),
 ("bookshelf_lr_1","bookshelf","living_room",7.5,4.5,P(material="wood",color="brown")),
 ("lamp_lr_1","lamp","living_room",2.5,0.5,P(color="black",kind="floor")),
 ("plant_lr_1","plant","living_room",7.5,0.5,P(size="large",kind="ficus")),
 ("fridge_k_1","refrigerator","kitchen",11.5,4.5,P(color="white",size="large")),
 ("sink_k_1","sink","kitchen",9.0,4.5,P(material="steel")),
 ("stove_k_1","stove","kitchen",10.0,4.5,P(color="black")),
 ("dishwasher_k_1","dishwasher","kitchen",8.5,3.5,P(color="white")),
 ("microwave_k_1","microwave","kitchen",11.0,3.0,P(color="silver")),
 ("coffee_machine_k_1","coffee_machine","kitchen",9.0,0.8,P(color="black")),
 ("table_k_1","table","kitchen",10.0,2.0,P(material="wood",shape="round")),
 ("chair_k_1","chair","kitchen",9.5,1.5,P(material="wood",color="brown")),
 ("chair_k_2","chair","kitchen",10.5,2.6,P(material="wood",color="brown")),
 ("trash_can_k_1","trash_can","kitchen",11.5,0.5,P(color="grey")),
 ("toilet_ba_1","toilet","bathroom",0.5,9.5,P(color="white",material="ceramic")),
 ("sink_ba_1","sink","bathroom",2.0,9.5,P(material="ceramic",color="white")),
 ("shower_ba_1","shower","bathroom",1.0,6.5,P(material="glass")),
 ("washing_machine_ba_1","washing_machine","bathroom",2.5,7.5,P(color="white")),
 ("mirror_ba_1","mirror","bathroom",2.0,8.8,P(shape="oval",size="small")),
 ("bed_b1_1","bed","bedroom_1",5.0,9.0,P(size="large",color="blue")),
 ("wardrobe_b1_1","wardrobe","bedroom_1",3.5,5.8,P(material="wood",color="white")),
 ("nightstand_b1_1","nightstand","bedroom_1",6.5,9.0,P(material="wood")),
 ("nightstand_b1_2","nightstand","bedroom_1",3.5,9.0,P(material="wood")),
 ("bed_b2_1","bed","bedroom_2",9.0,9.0,P(size="small",color="white")),
 ("wardrobe_b2_1","wardrobe","bedroom_2",10.5,6.0,P(material="wood",color="brown")),
 ("desk_b2_1","desk","bedroom_2",8.0,6.0,P(color="white",size="small",shape="rectangular")),
 ("chair_b2_1","chair","bedroom_2",8.2,7.0,P(color="white",material="plastic")),
 ("plant_b2_1","plant","bedroom_2",10.5,9.5,P(size="small",kind="cactus")),
 ("desk_o_1","desk","office",12.5,9.0,P(material="wood",size="large",shape="rectangular",color="brown")),
 ("chair_o_1","chair","office",12.5,8.2,P(color="black",material="mesh")),
 ("bookshelf_o_1","bookshelf","office",13.5,6.0,P(material="wood",color="white")),
 ("printer_o_1","printer","office",11.5,6.0,P(color="grey")),
 ("lamp_o_1","lamp","office",13.5,9.5,P(color="white",kind="desk")),
 ("chair_bal_1","chair","balcony",13.0,1.0,P(color="green",material="metal")),
 ("table_bal_1","table","balcony",14.0,2.0,P(material="metal",shape="round",size="small")),
 ("plant_bal_1","plant","balcony",14.5,4.5,P(size="medium",kind="olive")),
 ("grill_bal_1","grill","balcony",12.5,4.5,P(color="black",material="steel")),
]
START = (1.0, 1.5)
pos = {o[0]: (o[3], o[4]) for o in O}
m = {"start": {"x": START[0], "y": START[1]},
     "rooms": [{"id": r, "type": t, "objects": [o[0] for o in O if o[2] == r], "polygon": poly} for r, (t, poly) in rooms.items()],
     "objects": [{"id": i, "type": t, "position": {"x": x, "y": y}, "properties": p} for i, t, r, x, y, p in O]}
json.dump(m, open("map.json", "w"), indent=1)

def d(a, b): return math.dist(pos[a] if isinstance(a, str) else a, pos[b])
def greedy(frm, ids):
    """Nearest-first order; asserts every choice wins by >= 0.3 m."""
    out, cur, left = [], frm, list(ids)
    while left:
        ds = sorted((d(cur, i), i) for i in left)
        if len(ds) > 1: assert ds[1][0] - ds[0][0] >= 0.3, (cur, ds)
        out.append(ds[0][1]); left.remove(ds[0][1]); cur = ds[0][1]
    return out

E=lambda q,c,dec,gt,groups=None: {"query":q,"category":c,"decision":dec,"ground_truth":gt, **({"groups":groups} if groups else {})}
S=lambda q,i: E(q,"single_step","execute",[i])
def M(q, *groups):
    gt=[x for g in groups for x in g]; return E(q,"multi_step","execute",gt,[list(g) for g in groups])
A=lambda q: E(q,"ambiguous","clarify",[])
H=lambda q: E(q,"hallucination","reject",[])
C=lambda q: E(q,"semantic_conflict","reject",[])

# nearest-chair check from start
assert greedy(START, [o[0] for o in O if o[1]=="chair"])[0] == "chair_k_1"
plants = greedy(START, ["plant_lr_1","plant_b2_1","plant_bal_1"])
lr3 = greedy(START, ["tv_lr_1","bookshelf_lr_1","coffee_table_lr_1"])
ns = greedy(START, ["nightstand_b1_1","nightstand_b1_2"])
fd = greedy(START, ["stove_k_1","front_door_h_1"])
mp = greedy(START, ["microwave_k_1","printer_o_1"])
near_fridge = sorted((d("fridge_k_1", c), c) for c in ["chair_k_1","chair_k_2","chair_b2_1","chair_o_1","chair_bal_1"])
assert near_fridge[1][0]-near_fridge[0][0] >= 0.3 and near_fridge[0][1]=="chair_k_2", near_fridge
lamps = sorted((d("bed_b2_1", c), c) for c in ["lamp_lr_1","lamp_o_1"]); assert lamps[0][1]=="lamp_o_1"

data = [
 S("Go to the fridge.","fridge_k_1"),
 S("take me to the couch","sofa_lr_1"),
 S("kitchen sink pls","sink_k_1"),
 S("navigate to the bed in bedroom 2","bed_b2_1"),
 S("Go to the nearest chair.","chair_k_1"),
 S("go to the red armchair","armchair_lr_1"),
 S("I need to check the printer","printer_o_1"),
 S("the washing mashine","washing_machine_ba_1"),
 S("Could you head over to the office desk?","desk_o_1"),
 S("Go to the coffee machine please","coffee_machine_k_1"),
 M("Go to the stove and then the dishwasher.",["stove_k_1"],["dishwasher_k_1"]),
 M("Check the front door, then the shoe rack, then the toilet.",["front_door_h_1"],["shoe_rack_h_1"],["toilet_ba_1"]),
 M("go to the microwave after the fridge",["fridge_k_1"],["microwave_k_1"]),
 M("Visit the printer, but before that the sofa.",["sofa_lr_1"],["printer_o_1"]),
 M("Go to every plant",plants),
 M("go to the tv, the bookshelf in the living room and the coffee table in any order",lr3),
 M("First the bathroom sink, then the kitchen sink",["sink_ba_1"],["sink_k_1"]),
 M("go to the shower. after that the wardrobe in the second bedroom, finally the grill",["shower_ba_1"],["wardrobe_b2_1"],["grill_bal_1"]),
 M("check both nightstands then the bed in bedroom 1",ns,["bed_b1_1"]),
 M("Go to the toilet and the fridge",["toilet_ba_1"],["fridge_k_1"]),
 M("go to the printer last, the balcony table and the coffee machine",["table_bal_1"],["coffee_machine_k_1"],["printer_o_1"]),
 M("make sure the stove and the front door are checked first, then go to the office desk",fd,["desk_o_1"]),
 M("Go to the bed in bedroom 2 then the closest lamp",["bed_b2_1"],["lamp_o_1"]),
 M("go to the chair closest to the fridge, then the sofa",["chair_k_2"],["sofa_lr_1"]),
 M("Visit the white desk, then the blue armchair and then the green chair",["desk_b2_1"],["armchair_lr_2"],["chair_bal_1"]),
 M("after you check the washing machine go to the mirror in the hallway",["washing_machine_ba_1"],["mirror_h_1"]),
 M("go to the kitchen table, the office chair, the bathroom mirror",["table_k_1"],["chair_o_1"],["mirror_ba_1"]),
 M("Check the microwave and the printer, whichever is closer first, then the toilet.",mp,["toilet_ba_1"]),
 M("go to the sofa so that you can check the cushions, then the tv",["sofa_lr_1"],["tv_lr_1"]),
 A("Go to the chair."),
 A("go to the table"),
 A("take me to the bedroom"),
 A("go to the lamp"),
 A("Go to the sink"),
 A("go to the mirror then the fridge"),
 A("the plant"),
 A("go to the desk or the bookshelf"),
 A("Check the wardrobe"),
 A("go to the nightstand in the bedroom"),
 A("go to the kitchen"),
 A("go to the armchair in the living room"),
 A("go to the bed"),
 H("go to the piano"),
 H("take me to the garage"),
 H("Go to the fireplace then the sofa"),
 H("check the dryer"),
 H("go to the aquarium in the living room"),
 H("go to the bathtub"),
 H("go to the treadmill"),
 H("go to the fridge and then the wine cooler"),
 H("go to the shoe cabinet"),
 H("take me to the dining room"),
 H("go to the server rack"),
 H("go to the baby crib in bedroom 2"),
 C("go to the fridge in the bedroom"),
 C("go to the red sofa"),
 C("go to the toilet in the kitchen"),
 C("go to the leather sofa"),
 C("go to the round desk"),
 C("go to the printer in the living room"),
 C("go to the large bed in bedroom 2"),
 C("go to the stove then the green fridge"),
 C("go to the shower in bedroom 1"),
]

# Follow-up probes, written and labelled after the 63 above came back all right, before running them.
data += [
 S("go to the sofa, no wait, the tv","tv_lr_1"),
 S("go to the fridge. actually make it the microwave","microwave_k_1"),
 S("go to bedroom2 and check the wardrobe","wardrobe_b2_1"),
 S("go to the second bedroom's desk","desk_b2_1"),
 S("go to the farthest plant","plant_bal_1"),
 S("go to any chair on the balcony","chair_bal_1"),
 S("go to one of the armchairs","armchair_lr_2"),
 S("go to either the microwave or the printer","microwave_k_1"),
 S("go to the grey sofa","sofa_lr_1"),
 S("go to the small table","table_bal_1"),
 S("go to the metal chair","chair_bal_1"),
 S("go to the closet in bedroom 1","wardrobe_b1_1"),
 S("go to the bookcase in the office","bookshelf_o_1"),
 S("go to the lamp next to the sofa","lamp_lr_1"),
 S("go to the plant closest to the grill","plant_bal_1"),
 M("take me to the tv then back to the front door",["tv_lr_1"],["front_door_h_1"]),
 M("check the stove, the sink in the kitchen and the fridge, and do the fridge first",["fridge_k_1"],["stove_k_1"],["sink_k_1"]),
 M("go to the printer after the office desk but before the grill",["desk_o_1"],["printer_o_1"],["grill_bal_1"]),
 M("go to all the chairs in the kitchen",["chair_k_1","chair_k_2"]),
 M("visit each bookshelf and then the lamp in the office",["bookshelf_lr_1","bookshelf_o_1"],["lamp_o_1"]),
 M("goto the dishwaser then stove",["dishwasher_k_1"],["stove_k_1"]),
 M("go to the tv and the fridge, whichever is closer first",["tv_lr_1","fridge_k_1"]),
 M("Bring me to the microwave, and after that go to the trash can, so I can throw stuff away",["microwave_k_1"],["trash_can_k_1"]),
 M("go to the office desk, and before that the bed in bedroom 1, then the shower last",["bed_b1_1"],["desk_o_1"],["shower_ba_1"]),
 A("go to the wooden chair"),
 A("go to the round table"),
 A("go to the desk in the office or the bed in bedroom 1"),
 A("go to the couch and then the kitchen"),
 C("go to the coffee table in the kitchen"),
 C("go to the purple lamp"),
 C("go to the sink in bedroom 1"),
 H("go to the jacuzzi on the balcony"),
 H("go to the ironing board"),
]
# Probes the engine once got wrong were kept out here; both are fixed, so every entry is written.
WRONG: set[str] = set()
json.dump({"start": {"x": START[0], "y": START[1]}, "dataset": [e for e in data if e["query"] not in WRONG]}, open("dataset.json","w"), indent=1)
from collections import Counter; print(len(O), len(data), Counter(e["category"] for e in data))
print(plants, lr3, ns, fd, mp, near_fridge[:2])
