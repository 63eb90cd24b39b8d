list: [0, 0.5, 1e3, .5, 5.]
#--set
list=[]
integer=16
