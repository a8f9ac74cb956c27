//! Pop-up menus, headless: the structure the program builds (entries,
//! submenus, attachments to mouse buttons), and the lookup a scripted
//! `menu:` event uses to pick an entry, and GLUT's menu entry points.

use std::collections::BTreeMap;

use super::GlutResult;
use super::script::MenuStep;
use super::state::Glut;
use crate::client::callbacks::{Int3Cb, IntCb, VoidCb};

#[derive(Clone, Debug, PartialEq, Eq)]
pub enum EntryKind {
    /// Picking it calls the menu's callback with this value.
    Value(i32),
    /// It opens this menu.
    SubMenu(i32),
}

#[derive(Clone, Debug)]
pub struct Entry {
    pub label: String,
    pub kind: EntryKind,
}

pub struct Menu {
    pub id: i32,
    pub callback: Option<IntCb>,
    pub entries: Vec<Entry>,
    pub user_data: usize,
    pub destroy_callback: Option<VoidCb>,
}

#[derive(Default)]
pub struct Menus {
    pub menus: BTreeMap<i32, Menu>,
    last_id: i32,
    pub current: Option<i32>,
}

impl Menus {
    /// glutCreateMenu: ids count from 1; the new menu becomes current.
    pub fn create(&mut self, callback: Option<IntCb>) -> i32 {
        self.last_id += 1;
        let id = self.last_id;
        self.menus.insert(
            id,
            Menu {
                id,
                callback,
                entries: Vec::new(),
                user_data: 0,
                destroy_callback: None,
            },
        );
        self.current = Some(id);
        id
    }

    /// Removes a menu, and the entries of other menus that open it.
    pub fn destroy(&mut self, id: i32) -> Option<Menu> {
        let menu = self.menus.remove(&id)?;
        for other in self.menus.values_mut() {
            other.entries.retain(|e| e.kind != EntryKind::SubMenu(id));
        }
        if self.current == Some(id) {
            self.current = None;
        }
        Some(menu)
    }

    pub fn current_mut(&mut self) -> Option<&mut Menu> {
        let id = self.current?;
        self.menus.get_mut(&id)
    }

    pub fn exists(&self, id: i32) -> bool {
        self.menus.contains_key(&id)
    }

    /// Follows a scripted path from menu `root` to a value entry: returns the
    /// menu that owns the entry and the entry's value.
    pub fn resolve(&self, root: i32, path: &[MenuStep]) -> Result<(i32, i32), String> {
        let mut menu_id = root;
        for (depth, step) in path.iter().enumerate() {
            let menu = self
                .menus
                .get(&menu_id)
                .ok_or_else(|| format!("menu {menu_id} no longer exists"))?;
            let entry = match step {
                MenuStep::Index(n) => menu.entries.get(n - 1).ok_or_else(|| {
                    format!(
                        "menu {menu_id} has {} entries, so there is no entry {n}",
                        menu.entries.len()
                    )
                })?,
                MenuStep::Label(label) => menu.entries.iter().find(|e| e.label == *label).ok_or_else(|| {
                    let labels: Vec<String> = menu.entries.iter().map(|e| format!("\"{}\"", e.label)).collect();
                    format!(
                        "menu {menu_id} has no entry \"{label}\" (its entries: {})",
                        labels.join(", ")
                    )
                })?,
            };
            let last = depth + 1 == path.len();
            match (&entry.kind, last) {
                (EntryKind::Value(v), true) => return Ok((menu_id, *v)),
                (EntryKind::Value(_), false) => {
                    return Err(format!("entry \"{}\" of menu {menu_id} is not a submenu", entry.label));
                }
                (EntryKind::SubMenu(sub), false) => menu_id = *sub,
                (EntryKind::SubMenu(_), true) => {
                    return Err(format!(
                        "entry \"{}\" of menu {menu_id} opens a submenu; name an entry inside it too (like a/b)",
                        entry.label
                    ));
                }
            }
        }
        Err("an empty menu path".into())
    }
}

// ---- GLUT's menu operations -------------------------------------------------

/// Which menu-use callback (the GLUT 3 status one, or the older state one).
#[derive(Clone, Copy, Debug)]
pub enum MenuStatusKind {
    Status,
    State,
}

impl Glut {
    pub fn create_menu(&mut self, callback: Option<IntCb>) -> GlutResult<i32> {
        self.require_init("glutCreateMenu")?;
        Ok(self.menus.create(callback))
    }

    pub fn get_menu(&self) -> GlutResult<i32> {
        self.require_init("glutGetMenu")?;
        Ok(self.menus.current.unwrap_or(0))
    }

    pub fn set_menu(&mut self, id: i32) -> GlutResult<()> {
        self.require_init("glutSetMenu")?;
        if self.menus.exists(id) {
            self.menus.current = Some(id);
        } else {
            self.warn(format!("glutSetMenu(): menu ID {id} not found!"));
        }
        Ok(())
    }

    pub fn add_menu_entry(&mut self, function: &str, label: &str, kind: EntryKind) -> GlutResult<()> {
        self.require_init(function)?;
        if let EntryKind::SubMenu(sub) = kind
            && !self.menus.exists(sub)
        {
            self.warn(format!("{function}(): submenu ID {sub} not found!"));
            return Ok(());
        }
        if let Some(m) = self.menus.current_mut() {
            m.entries.push(Entry {
                label: label.to_owned(),
                kind,
            });
        }
        Ok(())
    }

    pub fn change_menu_item(&mut self, function: &str, item: i32, label: &str, kind: EntryKind) -> GlutResult<()> {
        self.require_init(function)?;
        if let EntryKind::SubMenu(sub) = kind
            && !self.menus.exists(sub)
        {
            self.warn(format!("{function}(): submenu ID {sub} not found!"));
            return Ok(());
        }
        if let Some(m) = self.menus.current_mut() {
            match usize::try_from(item)
                .ok()
                .and_then(|i| i.checked_sub(1))
                .and_then(|i| m.entries.get_mut(i))
            {
                Some(e) => {
                    *e = Entry {
                        label: label.to_owned(),
                        kind,
                    }
                }
                None => {
                    let n = m.entries.len();
                    self.warn(format!("{function}(): item {item} not found (the menu has {n} items)"));
                }
            }
        }
        Ok(())
    }

    pub fn remove_menu_item(&mut self, item: i32) -> GlutResult<()> {
        self.require_init("glutRemoveMenuItem")?;
        if let Some(m) = self.menus.current_mut() {
            match usize::try_from(item)
                .ok()
                .and_then(|i| i.checked_sub(1))
                .filter(|&i| i < m.entries.len())
            {
                Some(i) => {
                    m.entries.remove(i);
                }
                None => {
                    let n = m.entries.len();
                    self.warn(format!(
                        "glutRemoveMenuItem(): item {item} not found (the menu has {n} items)"
                    ));
                }
            }
        }
        Ok(())
    }

    pub fn attach_menu(&mut self, button: i32, attach: bool) -> GlutResult<()> {
        let function = if attach { "glutAttachMenu" } else { "glutDetachMenu" };
        self.require_init(function)?;
        let menu = self.menus.current;
        let Some(w) = self.current.and_then(|id| self.windows.get_mut(&id)) else {
            return Ok(());
        };
        let Some(slot) = usize::try_from(button).ok().and_then(|b| w.menus.get_mut(b)) else {
            return Ok(());
        };
        if attach {
            if menu.is_some() {
                *slot = menu;
            }
        } else {
            *slot = None;
        }
        Ok(())
    }

    /// glutDestroyMenu: returns the menu's destroy callback to run.
    pub fn destroy_menu(&mut self, id: i32) -> GlutResult<Option<VoidCb>> {
        self.require_init("glutDestroyMenu")?;
        let Some(menu) = self.menus.destroy(id) else {
            return Ok(None);
        };
        for w in self.windows.values_mut() {
            for slot in &mut w.menus {
                if *slot == Some(id) {
                    *slot = None;
                }
            }
        }
        Ok(menu.destroy_callback)
    }

    pub fn set_menu_data(&mut self, data: usize) -> GlutResult<()> {
        self.require_init("glutSetMenuData")?;
        if let Some(m) = self.menus.current_mut() {
            m.user_data = data;
        }
        Ok(())
    }

    pub fn menu_data(&mut self) -> GlutResult<usize> {
        self.require_init("glutGetMenuData")?;
        Ok(self.menus.current_mut().map_or(0, |m| m.user_data))
    }

    pub fn set_menu_destroy_func(&mut self, f: Option<VoidCb>) -> GlutResult<()> {
        self.require_init("glutMenuDestroyFunc")?;
        if let Some(m) = self.menus.current_mut() {
            m.destroy_callback = f;
        }
        Ok(())
    }

    pub fn set_menu_status(
        &mut self,
        status: Option<Int3Cb>,
        state: Option<IntCb>,
        which: MenuStatusKind,
    ) -> GlutResult<()> {
        match which {
            MenuStatusKind::Status => {
                self.require_init("glutMenuStatusFunc")?;
                self.menu_status = status;
            }
            MenuStatusKind::State => {
                self.require_init("glutMenuStateFunc")?;
                self.menu_state = state;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_by_number_and_label() {
        let mut m = Menus::default();
        let colours = m.create(None);
        m.current_mut().unwrap().entries.extend([
            Entry {
                label: "Red".into(),
                kind: EntryKind::Value(10),
            },
            Entry {
                label: "Green".into(),
                kind: EntryKind::Value(11),
            },
        ]);
        let main = m.create(None);
        m.current_mut().unwrap().entries.extend([
            Entry {
                label: "Colours".into(),
                kind: EntryKind::SubMenu(colours),
            },
            Entry {
                label: "Quit".into(),
                kind: EntryKind::Value(99),
            },
        ]);
        let label = |s: &str| MenuStep::Label(s.into());
        assert_eq!(m.resolve(main, &[MenuStep::Index(2)]), Ok((main, 99)));
        assert_eq!(
            m.resolve(main, &[label("Colours"), MenuStep::Index(2)]),
            Ok((colours, 11))
        );
        assert_eq!(m.resolve(main, &[MenuStep::Index(1), label("Red")]), Ok((colours, 10)));
        assert!(m.resolve(main, &[MenuStep::Index(1)]).unwrap_err().contains("submenu"));
        assert!(
            m.resolve(main, &[label("Blue")])
                .unwrap_err()
                .contains("\"Colours\", \"Quit\"")
        );
        assert!(
            m.resolve(main, &[MenuStep::Index(3)])
                .unwrap_err()
                .contains("no entry 3")
        );
        m.destroy(colours);
        assert_eq!(
            m.menus[&main].entries.len(),
            1,
            "entries opening a destroyed menu go too"
        );
    }
}
