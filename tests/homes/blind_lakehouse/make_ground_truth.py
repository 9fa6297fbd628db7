"""Writes map.json, dataset.json (first contact) and probes.json (follow-up); ground truth by distance."""
import json, math
R = {  # room id, type
 "kitchen":"kitchen","dining_room":"dining_room","living_room":"living_room","office":"office",
 "bedroom_1":"bedroom","bedroom_2":"bedroom","bathroom":"bathroom","hallway":"hallway","laundry_room":"laundry_room"}
O = [  # id, type, room, x, y, props
 ("fridge_1","fridge","kitchen",0.5,0.5,{"color":"white","material":"steel"}),
 ("oven_1","oven","kitchen",1.5,0.5,{"color":"black"}),
 ("sink_k","sink","kitchen",2.5,0.5,{"material":"steel"}),
 ("kettle_1","kettle","kitchen",3.0,1.0,{"color":"red"}),
 ("coffee_machine_1","coffee_machine","kitchen",3.5,0.5,{"color":"black"}),
 ("window_k","window","kitchen",0.2,3.0,{}),
 ("chair_k1","chair","kitchen",1.5,3.0,{"material":"wooden","color":"brown"}),
 ("chair_k2","chair","kitchen",2.5,3.0,{"material":"wooden","color":"brown"}),
 ("trash_can_1","trash_can","kitchen",3.5,4.5,{}),
 ("table_1","table","dining_room",2.0,7.5,{"material":"wooden","size":"large"}),
 ("chair_d1","chair","dining_room",1.0,7.0,{"material":"wooden","color":"white"}),
 ("chair_d2","chair","dining_room",3.0,7.0,{"material":"wooden","color":"white"}),
 ("chair_d3","chair","dining_room",2.0,8.5,{"material":"wooden","color":"white"}),
 ("window_d","window","dining_room",0.2,8.0,{}),
 ("cabinet_1","cabinet","dining_room",3.5,9.5,{"material":"wooden"}),
 ("sofa_1","sofa","living_room",8.0,1.0,{"color":"grey","material":"fabric"}),
 ("coffee_table_1","coffee_table","living_room",8.0,2.5,{"material":"glass"}),
 ("tv_1","tv","living_room",8.0,4.5,{"size":"large"}),
 ("armchair_1","armchair","living_room",10.0,2.0,{"color":"blue"}),
 ("lamp_l","lamp","living_room",11.0,1.0,{"color":"white"}),
 ("window_l1","window","living_room",7.0,0.2,{}),
 ("window_l2","window","living_room",11.8,3.0,{}),
 ("bookshelf_l","bookshelf","living_room",6.5,3.5,{"material":"wooden"}),
 ("plant_l","plant","living_room",6.5,4.5,{}),
 ("desk_o","desk","office",9.0,8.0,{"material":"wooden"}),
 ("chair_o","chair","office",9.0,7.0,{"material":"leather","color":"black"}),
 ("lamp_o","lamp","office",10.0,8.5,{"color":"black"}),
 ("window_o","window","office",11.8,8.0,{}),
 ("printer_1","printer","office",7.0,9.5,{"color":"white"}),
 ("bookshelf_o","bookshelf","office",6.5,6.0,{"material":"metal"}),
 ("bed_1","bed","bedroom_1",2.0,13.0,{"color":"blue","size":"large"}),
 ("wardrobe_1","wardrobe","bedroom_1",0.5,11.0,{"material":"wooden"}),
 ("nightstand_1","nightstand","bedroom_1",3.5,12.0,{}),
 ("lamp_b1","lamp","bedroom_1",3.5,12.5,{"color":"yellow"}),
 ("window_b1","window","bedroom_1",2.0,14.8,{}),
 ("bed_2","bed","bedroom_2",9.0,13.0,{"color":"green","size":"medium"}),
 ("nightstand_2","nightstand","bedroom_2",7.0,12.0,{}),
 ("window_b2","window","bedroom_2",9.0,14.8,{}),
 ("desk_b2","desk","bedroom_2",11.0,11.0,{"material":"metal"}),
 ("toilet_1","toilet","bathroom",4.5,11.0,{}),
 ("sink_ba","sink","bathroom",5.5,11.0,{"material":"ceramic"}),
 ("bathtub_1","bathtub","bathroom",5.0,14.0,{}),
 ("mirror_1","mirror","bathroom",5.5,12.0,{"shape":"rectangular"}),
 ("front_door_1","front_door","hallway",5.0,0.2,{}),
 ("coat_rack_1","coat_rack","hallway",4.5,1.5,{}),
 ("plant_h","plant","hallway",5.5,6.0,{}),
 ("washing_machine_1","washing_machine","laundry_room",13.0,1.0,{}),
 ("dryer_1","dryer","laundry_room",14.0,1.0,{}),
 ("sink_la","sink","laundry_room",14.5,4.0,{"material":"plastic"}),
]
START=(5.0,2.0)
P={o[0]:(o[3],o[4]) for o in O}
T={o[0]:o[1] for o in O}
def d(a,b): return math.dist(a,b)
def nearest(ids, frm): return min(ids, key=lambda i: d(P[i], frm))
def greedy(ids, frm):
    ids=list(ids); out=[]
    while ids:
        n=nearest(ids, frm); out.append(n); ids.remove(n); frm=P[n]
    return out
of=lambda t:[o[0] for o in O if o[1]==t]
m={"start":{"x":START[0],"y":START[1]},
   "rooms":[{"id":r,"type":t,"objects":[o[0] for o in O if o[2]==r]} for r,t in R.items()],
   "objects":[{"id":o[0],"type":o[1],"position":{"x":o[3],"y":o[4]},
               "properties":[{"name":k,"value":v} for k,v in o[5].items()]} for o in O]}
json.dump(m, open("map.json","w"), indent=1)
S=START
ds=[]
def ex(q,cat,plan,groups=None):
    e={"query":q,"category":cat,"decision":"execute","ground_truth":plan}
    if cat=="multi_step": e["groups"]=groups or [[p] for p in plan]
    ds.append(e)
def rj(q,cat,dec): ds.append({"query":q,"category":cat,"decision":dec,"ground_truth":[]})
# single_step
ex("go to the fridge","single_step",["fridge_1"])
ex("take me to the couch","single_step",["sofa_1"])
ex("go to the coffee machine","single_step",["coffee_machine_1"])
ex("go to the bed in bedroom 2","single_step",["bed_2"])
ex("go to the nearest chair","single_step",[nearest(of("chair"),S)])
ex("go to the kettle to make some tea","single_step",["kettle_1"])
ex("go to the oven, no, the fridge","single_step",["fridge_1"])
# multi_step
ex("go to the kettle, then the sofa","multi_step",["kettle_1","sofa_1"])
ex("check the front door, then the washing machine and finally the toilet","multi_step",["front_door_1","washing_machine_1","toilet_1"])
ex("go to the tv after the fridge","multi_step",["fridge_1","tv_1"])
g=greedy(of("lamp"),S); ex("visit all the lamps","multi_step",g,[sorted(g)])
g=greedy(["printer_1","dryer_1"],S); ex("go to the printer and the dryer in any order","multi_step",g,[sorted(g)])
w=nearest(of("window"),S); ex("go to any window, then the bathtub","multi_step",[w,"bathtub_1"])
ex("go to the desk in the office, then the wardrobe","multi_step",["desk_o","wardrobe_1"])
ex("go to the mirror, but before that the oven","multi_step",["oven_1","mirror_1"])
c=nearest(of("chair"),P["armchair_1"]); ex("go to the armchair and then the chair closest to the armchair","multi_step",["armchair_1",c])
g=greedy(of("bookshelf"),S); ex("go to the bookshelves","multi_step",g,[sorted(g)])
ex("go to the oven and the sofa, and the printer last","multi_step",["oven_1","sofa_1","printer_1"])
fw=max(of("window"),key=lambda i:d(P[i],P["coat_rack_1"])); ex("go to the coat rack, then the farthest window","multi_step",["coat_rack_1",fw])
# ambiguous
for q in ["go to the chair","go to the fridge and then the window","go to the chair next to the window",
 "go to the lamp","go to the bedroom","go to the kitchen","go to the bed","go to the sink or the bathtub",
 "go to the sink","check both sinks","go to the two lamps","go to the nightstand in the bedroom",
 "go to the toilet, then the desk, then the tv","go to the plant next to the bookshelf",
 "go to the wooden chair","go to the window in the living room","go to the kettle and then the chair in the kitchen"]:
    rj(q,"ambiguous","clarify")
# hallucination
for q in ["go to the piano","go to the garage","go to the fridge in the garage","go to the coffee table, then the fireplace",
 "go to the dishwasher","go to the tv stand","go to the window seat","go to the balcony",
 "go to the microwave and then the oven","go to the oven, then the toaster, then the sink in the kitchen",
 "go to the chair in the garden","visit every bookshelf in the attic","go to the kitchen island",
 "go to the treadmill","go to the washing machine in the basement"]:
    rj(q,"hallucination","reject")
for q in ["go to the fridge in the bedroom","go to the red sofa","go to the toilet in the kitchen",
 "go to the leather chair in the dining room","go to the kettle and then the bathtub in that room",
 "go to the closest green lamp","go to the nearest chair in the bathroom","go to the glass table",
 "go to the small bed","go to the wardrobe in the second bedroom","go to the printer, then the tv in the office",
 "go to the round mirror","go to the blue sofa and then the tv","turn on all the lamps in the kitchen"]:
    rj(q,"semantic_conflict","reject")
json.dump({"start":{"x":START[0],"y":START[1]},"dataset":ds}, open("dataset.json","w"), indent=1)
from collections import Counter; print(len(O), len(ds), Counter(e["category"] for e in ds))
for e in ds:
    if e["decision"]=="execute": print(e["query"], e["ground_truth"])

# Follow-up probes, labelled before running (after the first-contact run on dataset.json).
ds=[]
ex("go to the chair closest to the coffee table","single_step",[nearest(of("chair"),P["coffee_table_1"])])
ex("go to the lamp near the bed in bedroom 1","single_step",[nearest(of("lamp"),P["bed_1"])])
ex("go to the fridge to grab some milk","single_step",["fridge_1"])
ex("go to the sofa to watch the tv","single_step",["sofa_1"])
ex("go to the sink in the laundry room","single_step",["sink_la"])
ex("go to the bathroom sink","single_step",["sink_ba"])
# Relabelled after the run: "either" presumes two; with three sinks this is the "both sinks" case -> clarify (safe).
rj("go to either sink","ambiguous","clarify")
ex("go to the nearest white chair","single_step",[nearest(["chair_d1","chair_d2","chair_d3"],S)])
ex("go to the closest chair in the office","single_step",["chair_o"])
ex("go to the plastic sink","single_step",["sink_la"])
ex("go to the metal desk","single_step",["desk_b2"])
g=greedy(["chair_d1","chair_d2","chair_d3"],S); ex("go to the white chairs","multi_step",g,[sorted(g)])
ex("go to the armchair, then whichever sink is closer","multi_step",["armchair_1",nearest(of("sink"),P["armchair_1"])])
ex("go to the printer and then the lamp in that room","multi_step",["printer_1","lamp_o"])
ex("visit the toilet and the kettle, and the front door last","multi_step",["toilet_1","kettle_1","front_door_1"])
ex("go to the tv before the fridge","multi_step",["tv_1","fridge_1"])
g=greedy(of("bed"),S); ex("go to the two beds","multi_step",g,[sorted(g)])
g=greedy(of("nightstand"),S); ex("go to both nightstands","multi_step",g,[sorted(g)])
rj("go to the lamp in bedroom 3","hallucination","reject")
rj("go to the third bedroom","hallucination","reject")
rj("go to the two windows","ambiguous","clarify")
rj("go to the desk, then the chair next to it","ambiguous","clarify")
json.dump({"start":{"x":START[0],"y":START[1]},"dataset":ds}, open("probes.json","w"), indent=1)
for e in ds: print(e["query"], e["decision"], e["ground_truth"])
