# Gold for c09-gomaae.txt (batch A, written and annotated blind from the spec; CC0-1.0).
id: c09-gomaae
recipe: c09-gomaae.txt
steps:
  - n: 1
    tasks:
      - [wash, "F:ほうれん草", "S:よく"]  # rinse-off compound takes the first verb (rule 4); the soil removed is not coded
  - n: 2
    tasks:
      - [add, "A:湯", "A:塩"]  # the quantity word is not S
      - [add, "F:ほうれん草"]  # root end first: not coded
      - [parboil, "S:30秒"]
    dropped: [comment]
  - n: 3
    tasks:
      - [transfer, "A:冷水|水"]  # take-into verb (into something): transfer; cold water is water (A)
      - [rest, "S:手早く"]  # cool
      - [drain, "S:しっかり"]  # squeeze
      - [cut]
  - n: 4
    tasks:
      - [mix, "U:ボウル|ボール", "F:すりごま", "A:砂糖", "A:しょうゆ"]  # group ＊
      - [add, "F:ほうれん草"]
      - [mix]
    dropped: [comment, conditional]  # timing tip; only action optional (rule 8)
