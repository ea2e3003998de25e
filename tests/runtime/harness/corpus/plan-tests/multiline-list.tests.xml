<PlanTests><Roster File="r"/><Plans File="p"/><Test Name="t"><Partition Raps="a
  b	c,,d"/></Test></PlanTests>